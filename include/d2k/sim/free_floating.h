// A free-floating robot (ffController, ffEvaluator): a free joint at its root and no external
// force, so its momentum keeps its initial value, zero from rest. The base rows of the
// joint-space equations then read H_b qdot_b + H_bm qdot_m = 0: the base's velocity follows
// from the arm's, and a tool's twist is J* qdot_m with the generalized Jacobian
// J* = J_m - J_b H_b^-1 H_bm (Umetani and Yoshida; Leger's thesis 4.4.4). H comes from
// mj_fullM, J from MuJoCo's site Jacobians. The derivation is in docs/free-flyers.md.
#pragma once

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "d2k/model/configuration.h"
#include "d2k/model/mechanism.h"
#include "d2k/sim/task.h"

namespace d2k {

// a free-flying task (ffEvaluator) needs a robot whose base module floats on a free joint
// @throws InputError at the configuration's base module otherwise
void check_free_base(const Task& task, const Configuration& config, const Mechanism& mech);

// the first dof of the free joint that joins the model's robot to the world (a body whose
// parent is the world); -1 when there is none
int free_base_dof(const mjModel* m);

// the base's coupling to the rest at one pose: K = H_b^-1 H_b* (6 x nv), H_b* the base's
// six rows of the joint-space mass matrix. K's base columns are the identity.
class FreeFloatingCoupling {
 public:
  // base_dof: the free joint's first dof (free_base_dof), base_dof + 6 <= nv
  FreeFloatingCoupling(const mjModel* m, int base_dof);

  // K at d's pose; needs d->qM there (mj_crb after mj_comPos, as mj_step1 leaves it)
  void update(const mjModel* m, const mjData* d);

  // stacked tool Jacobians (rows x nv, world frame) -> J - J_b K: the generalized Jacobian in
  // the arm's columns, exactly zero in the base's
  void generalize(Eigen::Ref<Eigen::MatrixXd> jac);

  // qdot's base entries (6 of nv) set to -K_m qdot_m: the base velocity of zero momentum for
  // the arm's rates qdot_m
  void conserve_momentum(Eigen::Ref<Eigen::VectorXd> qdot) const;

  const Eigen::Matrix<double, 6, Eigen::Dynamic>& coupling() const { return k_; }
  int base_dof() const { return base_; }

 private:
  int base_;
  Eigen::MatrixXd mass_;                        // nv x nv: mj_fullM at the last update
  Eigen::Matrix<double, 6, Eigen::Dynamic> k_;  // 6 x nv: H_b^-1 H_b*
  Eigen::Matrix<double, Eigen::Dynamic, 6> jac_base_;  // rows x 6: J_b, scratch of generalize
};

// the momentum of the subtree of body `root` (the robot with what it carries), world frame
struct Momentum {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();   // kg m/s
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();  // kg m^2/s, about the subtree's centre of mass
};
// needs positions and velocities computed at d's state (mj_forward, or mj_step1); calls
// mj_subtreeVel
Momentum subtree_momentum(const mjModel* m, mjData* d, int root);

}  // namespace d2k
