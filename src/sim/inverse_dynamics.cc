// Recursive Newton-Euler over a per-model plan (include/d2k/sim/inverse_dynamics.h). Spatial
// vectors are MuJoCo's: motions [angular; linear], forces [torque; force], both in the world
// frame about the centre of mass of the body's kinematic tree, inertias as d->cinert's ten
// numbers (rotational inertia xx yy zz xy xz yz, mass times the centre-of-mass offset, mass).
#include "d2k/sim/inverse_dynamics.h"

#include <algorithm>

namespace d2k {
namespace {

constexpr int kBodyStride = 18;  // velocity, acceleration, force per body in the scratch

// out += vel x m, the product of two motions
inline void add_motion_cross(const mjtNum* vel, const mjtNum* m, mjtNum* out) {
  const mjtNum *w = vel, *v = vel + 3;
  out[0] += w[1] * m[2] - w[2] * m[1];
  out[1] += w[2] * m[0] - w[0] * m[2];
  out[2] += w[0] * m[1] - w[1] * m[0];
  out[3] += w[1] * m[5] - w[2] * m[4] + v[1] * m[2] - v[2] * m[1];
  out[4] += w[2] * m[3] - w[0] * m[5] + v[2] * m[0] - v[0] * m[2];
  out[5] += w[0] * m[4] - w[1] * m[3] + v[0] * m[1] - v[1] * m[0];
}

// out += vel x* f, a motion acting on a force
inline void add_force_cross(const mjtNum* vel, const mjtNum* f, mjtNum* out) {
  const mjtNum *w = vel, *v = vel + 3;
  out[0] += w[1] * f[2] - w[2] * f[1] + v[1] * f[5] - v[2] * f[4];
  out[1] += w[2] * f[0] - w[0] * f[2] + v[2] * f[3] - v[0] * f[5];
  out[2] += w[0] * f[1] - w[1] * f[0] + v[0] * f[4] - v[1] * f[3];
  out[3] += w[1] * f[5] - w[2] * f[4];
  out[4] += w[2] * f[3] - w[0] * f[5];
  out[5] += w[0] * f[4] - w[1] * f[3];
}

// out = inertia m: rotational part J w + h x v, linear part mass v + w x h (h = mass times
// the centre-of-mass offset)
inline void inertia_times(const mjtNum* inertia, const mjtNum* m, mjtNum* out) {
  const mjtNum *w = m, *v = m + 3, *h = inertia + 6;
  const mjtNum mass = inertia[9];
  out[0] = inertia[0] * w[0] + inertia[3] * w[1] + inertia[4] * w[2] + h[1] * v[2] - h[2] * v[1];
  out[1] = inertia[3] * w[0] + inertia[1] * w[1] + inertia[5] * w[2] + h[2] * v[0] - h[0] * v[2];
  out[2] = inertia[4] * w[0] + inertia[5] * w[1] + inertia[2] * w[2] + h[0] * v[1] - h[1] * v[0];
  out[3] = mass * v[0] + w[1] * h[2] - w[2] * h[1];
  out[4] = mass * v[1] + w[2] * h[0] - w[0] * h[2];
  out[5] = mass * v[2] + w[0] * h[1] - w[1] * h[0];
}

inline mjtNum dot6(const mjtNum* a, const mjtNum* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5];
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
    for (int k = 0; k < 3; ++k) s[9 + k] = -m->opt.gravity[k];
  }
  // outward: velocity and acceleration from the parent's, then the force the body needs.
  // The body's vectors are local arrays (no aliasing with the scratch), stored once.
  for (const BodyRecursion& b : plan.bodies) {
    const mjtNum* parent = s + kBodyStride * b.parent;
    mjtNum vel[6], acc[6];
    for (int k = 0; k < 6; ++k) {
      vel[k] = parent[k];
      acc[k] = parent[6 + k];
    }
    for (int r = b.motion_begin; r < b.motion_end; ++r) {
      const JointMotion jm = plan.motions[r];
      const mjtNum* c = cdof + 6 * jm.dof;
      const mjtNum* qv = qvel + jm.dof;
      mjtNum add[6];
      for (int k = 0; k < 6; ++k) add[k] = c[k] * qv[0];
      for (int n = 1; n < jm.count; ++n)
        for (int k = 0; k < 6; ++k) add[k] += c[6 * n + k] * qv[n];
      add_motion_cross(vel, add, acc);
      for (int k = 0; k < 6; ++k) vel[k] += add[k];
    }
    for (int j = b.dof_begin; j < b.dof_end; ++j)
      for (int k = 0; k < 6; ++k) acc[k] += cdof[6 * j + k] * qacc[j];
    const mjtNum* inertia = d->cinert + 10 * b.body;
    mjtNum momentum[6], force[6];
    inertia_times(inertia, vel, momentum);
    inertia_times(inertia, acc, force);
    add_force_cross(vel, momentum, force);
    mjtNum* out = s + kBodyStride * b.body;
    for (int k = 0; k < 6; ++k) {
      out[k] = vel[k];
      out[6 + k] = acc[k];
      out[12 + k] = force[k];
    }
  }
  // inward: each body carries its subtree's force, which its dofs take up
  for (auto b = plan.bodies.rbegin(); b != plan.bodies.rend(); ++b) {
    const mjtNum* force = s + kBodyStride * b->body + 12;
    for (int j = b->dof_begin; j < b->dof_end; ++j) efforts[j] = dot6(cdof + 6 * j, force);
    if (b->parent == 0) continue;
    mjtNum* parent_force = s + kBodyStride * b->parent + 12;
    for (int k = 0; k < 6; ++k) parent_force[k] += force[k];
  }
}

}  // namespace d2k
