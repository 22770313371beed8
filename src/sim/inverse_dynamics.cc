// Recursive Newton-Euler over a per-model plan (include/d2k/sim/inverse_dynamics.h), in
// MuJoCo's frame: the world frame with its origin O at the centre of mass of the body's
// kinematic tree; inertias as d->cinert's ten numbers (rotational inertia about O, xx yy zz
// xy xz yz; h, mass times the centre of mass relative to O; mass), forces [torque about O;
// force]. mj_rne's body force is I a + v x* (I v) with the spatial acceleration a; written
// with u = a_linear + w x v, the acceleration of the body point at O, it is
//   torque = J alpha + w x (J w) + h x u,   force = mass u + alpha x h + w x (w x h),
// and u follows from the parent's as u + (w_before + w_after) x (cdof_linear qvel) for each
// joint's run of dofs: the linear velocity is never needed, and fewer products are.
#include "d2k/sim/inverse_dynamics.h"

#include <algorithm>

namespace d2k {
namespace {

// per body in the scratch: angular velocity, angular acceleration, u (3 each), force (6)
constexpr int kBodyStride = 15;
constexpr int kForce = 9;

inline void cross(const mjtNum* a, const mjtNum* b, mjtNum* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// out = J x for the symmetric rotational inertia J of cinert
inline void rotational_inertia_times(const mjtNum* inertia, const mjtNum* x, mjtNum* out) {
  out[0] = inertia[0] * x[0] + inertia[3] * x[1] + inertia[4] * x[2];
  out[1] = inertia[3] * x[0] + inertia[1] * x[1] + inertia[5] * x[2];
  out[2] = inertia[4] * x[0] + inertia[5] * x[1] + inertia[2] * x[2];
}

inline mjtNum dot6(const mjtNum* a, const mjtNum* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
}

// the force one body needs (not its subtree's), from its angular velocity w, angular
// acceleration alpha and u, into out (6)
inline void body_force(const mjtNum* inertia, const mjtNum* w, const mjtNum* alpha, const mjtNum* u, mjtNum* out) {
  const mjtNum* h = inertia + 6;
  const mjtNum mass = inertia[9];
  mjtNum jw[3], jalpha[3], spin[3], lever[3], turn[3], wh[3], whirl[3];
  rotational_inertia_times(inertia, w, jw);
  rotational_inertia_times(inertia, alpha, jalpha);
  cross(w, jw, spin);
  cross(h, u, lever);
  cross(alpha, h, turn);
  cross(w, h, wh);
  cross(w, wh, whirl);
  for (int k = 0; k < 3; ++k) {
    out[k] = jalpha[k] + spin[k] + lever[k];
    out[3 + k] = mass * u[k] + turn[k] + whirl[k];
  }
}

// one joint's run of count dofs (cdof, qvel at its first) moves the body on: w gains
// cdof_angular qvel, alpha w_before x that, u (w_before + w_after) x (cdof_linear qvel)
inline void add_run(const mjtNum* c, const mjtNum* qv, int count, mjtNum* w, mjtNum* alpha, mjtNum* u) {
  mjtNum add[6];  // cdof qvel over the run
  for (int k = 0; k < 6; ++k) add[k] = c[k] * qv[0];
  for (int n = 1; n < count; ++n)
    for (int k = 0; k < 6; ++k) add[k] += c[6 * n + k] * qv[n];
  mjtNum both[3], turn[3], carry[3];  // w before plus after; the products
  for (int k = 0; k < 3; ++k) both[k] = w[k] + w[k] + add[k];
  cross(w, add, turn);
  cross(both, add + 3, carry);
  for (int k = 0; k < 3; ++k) {
    alpha[k] += turn[k];
    u[k] += carry[k];
    w[k] += add[k];
  }
}

// one dof's acceleration qacc along its cdof c
inline void add_acceleration(const mjtNum* c, mjtNum qacc, mjtNum* alpha, mjtNum* u) {
  for (int k = 0; k < 3; ++k) {
    alpha[k] += c[k] * qacc;
    u[k] += c[3 + k] * qacc;
  }
}

}  // namespace

InverseDynamicsPlan plan_inverse_dynamics(const mjModel* m) {
  InverseDynamicsPlan plan;
  for (int i = 1; i < m->nbody; ++i) {
    // a body welded to the world moves with it, and no dof takes up its force
    if (m->body_weldid[i] == 0) continue;
    BodyRecursion b;
    b.body = i;
    const int parent = m->body_parentid[i];
    b.parent = m->body_weldid[parent] == 0 ? 0 : parent;
    b.motion_begin = static_cast<int>(plan.motions.size());
    for (int j = m->body_jntadr[i]; j < m->body_jntadr[i] + m->body_jntnum[i]; ++j) {
      const int dof = m->jnt_dofadr[j];
      switch (m->jnt_type[j]) {
        case mjJNT_FREE:
          plan.motions.push_back({dof, 3});
          plan.motions.push_back({dof + 3, 3});
          break;
        case mjJNT_BALL:
          plan.motions.push_back({dof, 3});
          break;
        default:  // hinge, slide
          plan.motions.push_back({dof, 1});
      }
    }
    b.motion_end = static_cast<int>(plan.motions.size());
    // body_dofadr is -1 for a body without dofs
    b.dof_begin = m->body_dofnum[i] > 0 ? m->body_dofadr[i] : 0;
    b.dof_end = b.dof_begin + m->body_dofnum[i];
    plan.bodies.push_back(b);
  }
  return plan;
}

InverseDynamicsScratch make_inverse_dynamics_scratch(const mjModel* m) {
  return {std::vector<mjtNum>(static_cast<size_t>(kBodyStride) * m->nbody, 0.0)};
}

void joint_efforts(const mjModel* m, const InverseDynamicsPlan& plan, const mjData* d, const mjtNum* qvel,
                   const mjtNum* qacc, InverseDynamicsScratch& scratch, mjtNum* efforts) {
  mjtNum* const s = scratch.body.data();
  const mjtNum* const cdof = d->cdof;
  // the world is at rest and accelerates against gravity, which so reaches every body
  std::fill(s, s + kBodyStride, 0.0);
  if (!(m->opt.disableflags & mjDSBL_GRAVITY)) {
    for (int k = 0; k < 3; ++k) s[6 + k] = -m->opt.gravity[k];
  }
  // outward: motion from the parent's, then the force the body needs
  for (const BodyRecursion& b : plan.bodies) {
    const mjtNum* parent = s + kBodyStride * b.parent;
    mjtNum w[3], alpha[3], u[3];
    for (int k = 0; k < 3; ++k) {
      w[k] = parent[k];
      alpha[k] = parent[3 + k];
      u[k] = parent[6 + k];
    }
    if (b.dof_end - b.dof_begin == 1) {
      // one hinge or slide, most bodies: the same, with the counts known
      add_run(cdof + 6 * b.dof_begin, qvel + b.dof_begin, 1, w, alpha, u);
      add_acceleration(cdof + 6 * b.dof_begin, qacc[b.dof_begin], alpha, u);
    } else {
      for (int r = b.motion_begin; r < b.motion_end; ++r) {
        const JointMotion jm = plan.motions[r];
        add_run(cdof + 6 * jm.dof, qvel + jm.dof, jm.count, w, alpha, u);
      }
      for (int j = b.dof_begin; j < b.dof_end; ++j) add_acceleration(cdof + 6 * j, qacc[j], alpha, u);
    }
    mjtNum* out = s + kBodyStride * b.body;
    for (int k = 0; k < 3; ++k) {
      out[k] = w[k];
      out[3 + k] = alpha[k];
      out[6 + k] = u[k];
    }
    body_force(d->cinert + 10 * b.body, w, alpha, u, out + kForce);
  }
  // inward: each body carries its subtree's force, which its dofs take up
  for (auto b = plan.bodies.rbegin(); b != plan.bodies.rend(); ++b) {
    const mjtNum* force = s + kBodyStride * b->body + kForce;
    for (int j = b->dof_begin; j < b->dof_end; ++j) efforts[j] = dot6(cdof + 6 * j, force);
    if (b->parent == 0) continue;
    mjtNum* parent_force = s + kBodyStride * b->parent + kForce;
    for (int k = 0; k < 6; ++k) parent_force[k] += force[k];
  }
}

}  // namespace d2k
