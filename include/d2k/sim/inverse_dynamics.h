// Joint efforts by recursive Newton-Euler for the kinematic evaluator: the quantity MuJoCo's
// mj_rne(m, d, 1, result) gives after mj_comVel (inertial, Coriolis and centrifugal, gravity
// terms), in MuJoCo's conventions (motions and forces in the world frame about each tree's
// centre of mass, d->cdof and d->cinert from mj_comPos), at a fraction of its cost. MuJoCo's
// generic loops spend most of their time on calls and loop control for 6-vectors; here one
// pass over a per-model plan does velocities, accelerations and body forces together, cdof_dot
// is never formed, and the body forces are written in fewer products (src/sim/inverse_dynamics.cc).
//
// Unlike mj_comVel, nothing is written to mjData: d->cvel and d->cdof_dot keep what they had
// (code that reads them, such as mj_objectVelocity, still needs mj_comVel first).
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace d2k {

// a run of dofs that mj_comVel crosses with one body velocity: a hinge or slide alone, a
// ball's three dofs, a free joint's translations, then its rotations (MuJoCo gives free
// translations cdof_dot 0; crossed with the velocity of the world, their top-level body's
// parent, they add exactly 0 too)
struct JointMotion {
  int dof = 0;    // first MuJoCo dof
  int count = 1;  // dofs, 1 or 3
};

// one body of the recursion
struct BodyRecursion {
  int body = 0;                        // MuJoCo body
  int parent = 0;                      // its parent body (0: the world)
  int motion_begin = 0, motion_end = 0;  // its joints' runs, [begin, end) in motions
  int dof_begin = 0, dof_end = 0;      // its dofs, [begin, end)
};

// what the recursion needs of a model, found once per model
struct InverseDynamicsPlan {
  std::vector<BodyRecursion> bodies;  // every body but the world, parents first (MuJoCo order)
  std::vector<JointMotion> motions;   // by body, in dof order
};

// per-body working space of joint_efforts, sized once per model
struct InverseDynamicsScratch {
  // nbody x 16, per body: pairs (angular acceleration rad/s^2, acceleration m/s^2 of the body
  // point at the tree's centre of mass) for x, y, z; pairs (torque N m, force N) for x, y, z;
  // angular velocity (rad/s, 3); one unused
  std::vector<mjtNum> body;
};

InverseDynamicsPlan plan_inverse_dynamics(const mjModel* m);
InverseDynamicsScratch make_inverse_dynamics_scratch(const mjModel* m);

// efforts (nv) = M(qpos) qacc + C(qpos, qvel) qvel + g(qpos), gravity as m->opt (and
// mjDSBL_GRAVITY) say, with qvel and qacc (nv each) at d's positions: d must hold
// mj_kinematics and mj_comPos (or body_kinematics and com_positions, kinematics.h: the same
// doubles) at those positions. Allocates nothing.
void joint_efforts(const mjModel* m, const InverseDynamicsPlan& plan, const mjData* d, const mjtNum* qvel,
                   const mjtNum* qacc, InverseDynamicsScratch& scratch, mjtNum* efforts);

}  // namespace d2k
