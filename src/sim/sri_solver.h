// The sriController's numerics and the scratch it reuses across steps, behind SriController
// (include/d2k/sim/sri_controller.h): the weighted Jacobian, its one-sided Jacobi SVD warm-started
// from the previous step, the Gram-matrix path for well-conditioned steps, and w_ref.
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "d2k/sim/sri_controller.h"

namespace d2k {

class SriSolver {
 public:
  SriSolver(const SriParams& params, SriJoints joints, const SriCosts& costs);
  const SriResult& solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                         const Eigen::Ref<const Eigen::VectorXd>& xdot,
                         const Eigen::Ref<const Eigen::VectorXd>& q);
  void set_mode(SriMode m);
  SriMode mode() const { return mode_; }
  void reset() { w_ref_ = 0; }
  const SriParams& params() const { return params_; }

 private:
  const SriResult& fail(SriStatus s, Eigen::Index n);
  // zero joint velocities and an Ok status: what a step with nothing to move returns
  const SriResult& still(Eigen::Index n);
  // solve() for J of M x N; M, N > 0 are sizes known when compiling (0: only at run time), so
  // the loops over them unroll
  template <int M, int N>
  const SriResult& solve_sized(const Eigen::Ref<const Eigen::MatrixXd>& J,
                               const Eigen::Ref<const Eigen::VectorXd>& xdot,
                               const Eigen::Ref<const Eigen::VectorXd>& q);
  template <int M, int N>
  Eigen::Index weigh_columns(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& xdot,
                             const Eigen::Ref<const Eigen::VectorXd>& q);
  bool avoids_limits(const Eigen::Ref<const Eigen::VectorXd>& q);
  template <int M, int N>
  bool solve_by_svd(const double* xdot, bool avoid, double& w, double& lam, Eigen::Index& r);
  template <int N>
  void avoid_limits_in_null_space(Eigen::Index r, bool wide);
  bool joint_velocities(Eigen::Index n, double& vs);
  template <int M>
  double task_rate(const Eigen::Ref<const Eigen::MatrixXd>& J);
  // js_ = U diag(sigma_) V^T (thin, decreasing) by one-sided Jacobi rotations of the columns
  // of js_^T w_ (js_ w_ with fewer DOFs than rows), w_ warm-started from the previous call
  // (docs/controllers.md). U and V are left in w_ and g_, in the order order_. Picks the
  // decompose_sized for js_ (M x N as for solve_sized)
  template <int M, int N>
  void decompose();
  // the same for k = min(m, n) and len = max(m, n) equal to K and Len when these are > 0
  template <int K, int Len>
  void decompose_sized();
  template <int K, int Len>
  void start_columns();
  template <int K, int Len>
  bool jacobi_sweep();
  void sort_singular_values();
  // the pseudo-inverse solution through the L D L^T factor of Js Js^T (or of Js^T Js with
  // fewer DOFs than rows), where that is exact and needs no damping: Js certainly well
  // conditioned (docs/controllers.md). Writes y_ (and the null-space term), w and the rank; false when
  // the SVD has to decide, with no state changed
  template <int M, int N>
  bool solve_well_conditioned(const double* xdot, bool avoid, double& w, Eigen::Index& r);
  // the same for a Gram matrix of K x K, K = min(m, n) known when compiling (and
  // Len = max(m, n) when > 0): the loops over it unroll
  template <int K, int Len>
  bool solve_gram(const double* xdot, bool avoid, double& w, Eigen::Index& r);
  template <int K, int Len>
  bool factor_gram(double* l, double* inverse);
  template <int K, int Len>
  void solve_by_factor(const double* l, const double* inverse, const double* xdot, bool avoid);
  // w_ref after taking in w (forgotten first when the rows or the rank changed), without and
  // with keeping it
  double reference_with(Eigen::Index rows, Eigen::Index rank, double w) const;
  double reference_manipulability(Eigen::Index rows, Eigen::Index rank, double w);

  SriParams params_;
  SriJoints joints_;
  SriCosts costs_;
  SriStatus setup_status_ = SriStatus::Ok;
  SriMode mode_ = SriMode::Normal;
  double w_ref_ = 0;          // largest manipulability since reset (units of w)
  Eigen::Index last_rows_ = -1;  // J rows at the previous call; a change forgets w_ref
  Eigen::Index last_rank_ = -1;  // rank at the previous call; a change forgets w_ref
  double last_conditioning_ = 1;  // sigma_r^2 / sigma_1^2 of the last SVD step (0 below full rank); 1 after a Gram-path step

  // the well-conditioned path's Gram matrix has k = min(m, n) <= this many rows (one end
  // effector); larger ones go to the SVD
  static constexpr int kFastMaxRows = 6;

  std::vector<Eigen::Index> limited_;  // the joints with position limits (indices into q)
  Eigen::VectorXd mode_scale_;  // n: column scale 1/sqrt(cost) in mode_, 0 for DOFs the mode leaves out

  // scratch reused across calls
  Eigen::VectorXd scale_;     // n: column scale 1/sqrt(cost), 0 for inactive DOFs
  Eigen::MatrixXd js_;        // m x n: J diag(scale)
  Eigen::VectorXd sigma_;     // k: singular values, decreasing
  Eigen::MatrixXd w_;         // k x k orthogonal, k = min(m, n): the rotations so far (U, or V when n < m)
  Eigen::MatrixXd g_;         // n x k: js_^T w_ (m x k: js_ w_ when n < m), its columns made orthogonal
  Eigen::VectorXd norm2_;     // k: squared norms of the columns of g_
  std::vector<Eigen::Index> order_;  // columns of g_ and w_ by decreasing norm
  std::vector<JacobiPair> round_pairs_;  // jacobi_rounds(round_k_), made again when k changes
  Eigen::Index round_k_ = -1;            // the k of round_pairs_ (-1: none yet)
  struct JacobiTurn {
    bool on;        // the pair is rotated
    double cs, sn;  // cosine and sine of its rotation
  };
  std::vector<JacobiTurn> turns_;  // k / 2: one round's rotations
  Eigen::VectorXd tmp_k_;     // min(m, n)
  Eigen::VectorXd tmp_m_;     // m: J qdot when m is not known when compiling
  Eigen::VectorXd y_;         // n: solution in weighted coordinates
  Eigen::VectorXd grad_;      // n: scale * grad H
  SriResult result_;
};

}  // namespace d2k
