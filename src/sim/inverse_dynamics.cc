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

#include <cstring>

namespace d2k {
namespace {

// two doubles in one SSE2 register (x86-64's baseline): two 3-vectors worked on together, a
// pair of numbers per component
typedef mjtNum Lanes __attribute__((vector_size(16)));

// the scratch's doubles as lanes and back (memcpy: no alignment or aliasing assumed)
inline Lanes load(const mjtNum* p) {
  Lanes x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
inline void store(mjtNum* p, Lanes x) { std::memcpy(p, &x, sizeof x); }

// per body in the scratch: pairs (alpha_k, u_k) for k = 0..2, pairs (torque_k, force_k), then
// the angular velocity w
constexpr int kBodyStride = 16;
constexpr int kForce = 6;
constexpr int kSpin = 12;

// a body's part of the scratch (bodies are never negative: unsigned saves a sign extension)
inline mjtNum* state(mjtNum* s, int body) { return s + kBodyStride * static_cast<unsigned>(body); }

inline Lanes pair(mjtNum low, mjtNum high) { return Lanes{low, high}; }

// lane by lane, out = a x b
inline void cross(const Lanes* a, const Lanes* b, Lanes* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

inline void cross(const mjtNum* a, const mjtNum* b, mjtNum* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// one joint's run of count dofs (cdof, qvel at its first) moves the body on: w gains
// cdof_angular qvel, alpha w_before x that, u (w_before + w_after) x (cdof_linear qvel)
inline void add_run(const mjtNum* c, const mjtNum* qv, int count, mjtNum* w, Lanes* alpha_u) {
  Lanes add[3];  // (cdof_angular, cdof_linear) qvel over the run
  for (int k = 0; k < 3; ++k) add[k] = pair(c[k], c[3 + k]) * qv[0];
  for (int n = 1; n < count; ++n)
    for (int k = 0; k < 3; ++k) add[k] += pair(c[6 * n + k], c[6 * n + 3 + k]) * qv[n];
  Lanes left[3], products[3];  // (w_before, w_before + w_after); then crossed with add
  for (int k = 0; k < 3; ++k) left[k] = pair(w[k], w[k] + w[k] + add[k][0]);
  cross(left, add, products);
  for (int k = 0; k < 3; ++k) {
    alpha_u[k] += products[k];
    w[k] += add[k][0];
  }
}

// one dof's acceleration qacc along its cdof c
inline void add_acceleration(const mjtNum* c, mjtNum qacc, Lanes* alpha_u) {
  for (int k = 0; k < 3; ++k) alpha_u[k] += pair(c[k], c[3 + k]) * qacc;
}

// the force one body needs (not its subtree's) from w and (alpha, u), as pairs (torque_k,
// force_k) into out
inline void body_force(const mjtNum* inertia, const mjtNum* w, const Lanes* alpha_u, Lanes* out) {
  const mjtNum* h = inertia + 6;
  const mjtNum mass = inertia[9];
  // (J w, J alpha)
  Lanes w_alpha[3], j[3];
  for (int k = 0; k < 3; ++k) w_alpha[k] = pair(w[k], alpha_u[k][0]);
  j[0] = inertia[0] * w_alpha[0] + inertia[3] * w_alpha[1] + inertia[4] * w_alpha[2];
  j[1] = inertia[3] * w_alpha[0] + inertia[1] * w_alpha[1] + inertia[5] * w_alpha[2];
  j[2] = inertia[4] * w_alpha[0] + inertia[5] * w_alpha[1] + inertia[2] * w_alpha[2];
  // (w x J w, w x h) and (h x alpha, h x u)
  Lanes ww[3], jw_h[3], hh[3], spin_wh[3], h_alpha_u[3];
  for (int k = 0; k < 3; ++k) {
    ww[k] = pair(w[k], w[k]);
    jw_h[k] = pair(j[k][0], h[k]);
    hh[k] = pair(h[k], h[k]);
  }
  cross(ww, jw_h, spin_wh);
  cross(hh, alpha_u, h_alpha_u);
  const mjtNum wh[3] = {spin_wh[0][1], spin_wh[1][1], spin_wh[2][1]};
  mjtNum whirl[3];
  cross(w, wh, whirl);
  for (int k = 0; k < 3; ++k) {
    out[k] = pair(j[k][1] + spin_wh[k][0] + h_alpha_u[k][1],
                  mass * alpha_u[k][1] - h_alpha_u[k][0] + whirl[k]);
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

// On x86-64 the baseline (SSE2) has two-operand arithmetic only, and its register copies are a
// fifth of this function: AVX's three-operand forms take it from 1.9 k to 1.5 k instructions a
// step on arm_path. The loader picks the clone for the CPU; without FMA both do the same IEEE
// operations in the same order, so the efforts agree to the bit.
#if defined(__x86_64__)
__attribute__((target_clones("avx", "default")))
#endif
void joint_efforts(const mjModel* m, const InverseDynamicsPlan& plan, const mjData* d, const mjtNum* qvel,
                   const mjtNum* qacc, InverseDynamicsScratch& scratch, mjtNum* efforts) {
  mjtNum* const s = scratch.body.data();
  const mjtNum* const cdof = d->cdof;
  // the world is at rest and accelerates against gravity, which so reaches every body (its
  // force is never read)
  const bool gravity = !(m->opt.disableflags & mjDSBL_GRAVITY);
  for (int k = 0; k < 3; ++k) {
    s[2 * k] = 0;
    s[2 * k + 1] = gravity ? -m->opt.gravity[k] : 0;
    s[kSpin + k] = 0;
  }
  // outward: motion from the parent's, then the force the body needs
  for (const BodyRecursion& b : plan.bodies) {
    const mjtNum* parent = state(s, b.parent);
    mjtNum w[3] = {parent[kSpin], parent[kSpin + 1], parent[kSpin + 2]};
    Lanes alpha_u[3];
    for (int k = 0; k < 3; ++k) alpha_u[k] = load(parent + 2 * k);
    if (b.dof_end - b.dof_begin == 1) {
      // one hinge or slide, most bodies: the same, with the counts known
      add_run(cdof + 6 * b.dof_begin, qvel + b.dof_begin, 1, w, alpha_u);
      add_acceleration(cdof + 6 * b.dof_begin, qacc[b.dof_begin], alpha_u);
    } else {
      for (int r = b.motion_begin; r < b.motion_end; ++r) {
        const JointMotion jm = plan.motions[r];
        add_run(cdof + 6 * jm.dof, qvel + jm.dof, jm.count, w, alpha_u);
      }
      for (int j = b.dof_begin; j < b.dof_end; ++j) add_acceleration(cdof + 6 * j, qacc[j], alpha_u);
    }
    mjtNum* out = state(s, b.body);
    Lanes force[3];
    body_force(d->cinert + 10 * b.body, w, alpha_u, force);
    for (int k = 0; k < 3; ++k) {
      store(out + 2 * k, alpha_u[k]);
      store(out + kForce + 2 * k, force[k]);
      out[kSpin + k] = w[k];
    }
  }
  // inward: each body carries its subtree's force, which its dofs take up
  for (auto b = plan.bodies.rbegin(); b != plan.bodies.rend(); ++b) {
    const mjtNum* f = state(s, b->body) + kForce;
    const Lanes force[3] = {load(f), load(f + 2), load(f + 4)};
    for (int j = b->dof_begin; j < b->dof_end; ++j) {
      const mjtNum* c = cdof + 6 * j;
      const Lanes sum = pair(c[0], c[3]) * force[0] + pair(c[1], c[4]) * force[1] + pair(c[2], c[5]) * force[2];
      efforts[j] = sum[0] + sum[1];
    }
    if (b->parent == 0) continue;
    mjtNum* parent_force = state(s, b->parent) + kForce;
    for (int k = 0; k < 3; ++k) store(parent_force + 2 * k, load(parent_force + 2 * k) + force[k]);
  }
}

}  // namespace d2k
