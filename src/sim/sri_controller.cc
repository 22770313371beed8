#include "d2k/sim/sri_controller.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

namespace d2k {
namespace {

// singular values below this fraction of the largest count as exact zeros
constexpr double kRankTol = 1e-9;
// one-sided Jacobi: columns count as orthogonal when their cosine is below this; at most this
// many sweeps (convergence is quadratic: from the identity a 6x6 takes about six)
constexpr double kOrthoTol = 1e-12;
constexpr int kMaxSweeps = 60;
// the pseudo-inverse through a Gram matrix needs sigma_k^2 / sigma_1^2 at least this (rounding
// error grows with its inverse; below it the SVD takes over)
constexpr double kFastMinConditioning = 1e-4;

bool non_negative(double x) { return std::isfinite(x) && x >= 0; }

SriStatus check_params(const SriParams& p) {
  bool ok = non_negative(p.mu) && non_negative(p.lambda0) && non_negative(p.min_rate) &&
            non_negative(p.ignore_limit_thresh) && non_negative(p.gradient_step_size);
  return ok ? SriStatus::Ok : SriStatus::InvalidParams;
}

SriStatus check_joints(const SriJoints& j) {
  const std::size_t n = static_cast<std::size_t>(j.lower.size());
  if (static_cast<std::size_t>(j.upper.size()) != n ||
      static_cast<std::size_t>(j.qdot_max.size()) != n || j.limited.size() != n ||
      j.is_base.size() != n) {
    return SriStatus::InvalidJoints;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    // NaN fails every comparison, so `!(x > 0)` also rejects it
    if (!(j.qdot_max(k) > 0)) return SriStatus::InvalidJoints;
    if (j.limited[i] && !(std::isfinite(j.lower(k)) && std::isfinite(j.upper(k)) &&
                          j.lower(k) < j.upper(k))) {
      return SriStatus::InvalidJoints;
    }
  }
  return SriStatus::Ok;
}

SriStatus check_costs(const SriCosts& c) {
  auto good = [](double x) { return std::isfinite(x) && x > 0; };
  return good(c.base) && good(c.sim_chain) && good(c.chain) ? SriStatus::Ok
                                                              : SriStatus::InvalidCosts;
}

}  // namespace

const char* to_string(SriStatus s) {
  switch (s) {
    case SriStatus::Ok: return "ok";
    case SriStatus::InvalidParams: return "an sriController parameter is negative or not finite";
    case SriStatus::InvalidJoints:
      return "the joint description is inconsistent (sizes, empty limit range or speed limit <= 0)";
    case SriStatus::InvalidCosts: return "a motion cost is not a finite positive number";
    case SriStatus::BadDimensions: return "the Jacobian, twist and joint vectors differ in size";
    case SriStatus::NonFiniteInput: return "the Jacobian, twist or joint positions hold a NaN or infinity";
    case SriStatus::NonFiniteResult: return "the joint velocities overflowed";
  }
  return "unknown sriController status";
}

SriController::SriController(const SriParams& params, SriJoints joints, const SriCosts& costs)
    : params_(params), joints_(std::move(joints)), costs_(costs) {
  setup_status_ = check_params(params_);
  if (setup_status_ == SriStatus::Ok) setup_status_ = check_joints(joints_);
  if (setup_status_ == SriStatus::Ok) setup_status_ = check_costs(costs_);
}

void SriController::set_mode(SriMode m) {
  mode_ = m;
  w_ref_ = 0;
}

const SriResult& SriController::fail(SriStatus s, Eigen::Index n) {
  result_.qdot.setZero(n);
  result_.manipulability = 0;
  result_.lambda = 0;
  result_.velocity_scale = 1;
  result_.rate = 0;
  result_.rank = 0;
  result_.status = s;
  return result_;
}

const SriResult& SriController::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& xdot,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Index n = J.cols();
  const Eigen::Index m = J.rows();
  if (setup_status_ != SriStatus::Ok) return fail(setup_status_, n);
  if (n != joints_.lower.size() || q.size() != n || xdot.size() != m) {
    return fail(SriStatus::BadDimensions, n);
  }
  if (!J.allFinite() || !xdot.allFinite() || !q.allFinite()) {
    return fail(SriStatus::NonFiniteInput, n);
  }
  // column weights: inactive DOFs (mode, or no effect on any end effector with a path) get 0
  const double chain_cost = mode_ == SriMode::Normal ? costs_.sim_chain : costs_.chain;
  const double base_cost = mode_ == SriMode::Normal ? costs_.base : 1.0;
  scale_.resize(n);
  Eigen::Index active = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const bool base = joints_.is_base[static_cast<std::size_t>(j)];
    const bool off = (mode_ == SriMode::FindBasePose && !base) || (J.col(j).array() == 0).all();
    scale_(j) = off ? 0.0 : 1.0 / std::sqrt(base ? base_cost : chain_cost);
    if (!off) ++active;
  }
  js_.noalias() = J * scale_.asDiagonal();

  result_.qdot.setZero(n);
  result_.manipulability = 0;
  result_.lambda = 0;
  result_.velocity_scale = 1;
  result_.rate = 0;
  result_.rank = 0;
  result_.status = SriStatus::Ok;
  if (active == 0 || m == 0) return result_;

  // null-space joint-limit avoidance wants y -= k P S grad H (P: projector onto the null space of Js)
  bool avoid = false;
  if ((params_.do_gradient_descent & 1) && params_.gradient_step_size > 0) {
    grad_.resize(n);
    joint_limit_gradient(q, joints_, grad_);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (scale_(j) == 0) grad_(j) = 0;
    }
    avoid = grad_.norm() > params_.ignore_limit_thresh;
    if (avoid) grad_.array() *= scale_.array();
  }

  double w = 0, lam = 0;
  Eigen::Index r = 0;
  if (!solve_well_conditioned(xdot, avoid, w, r)) {
    // weighted Jacobian Js = U diag(sigma) V^T, singular values in decreasing order
    decompose();
    const auto& sigma = sigma_;
    const double s1 = sigma(0);
    if (!(s1 > 0)) return result_;

    // rank r: singular values below kRankTol sigma1 are directions no DOF moves (out-of-plane
    // rows of a planar robot, an exact singularity) and take no part in w or the inverse
    while (r < sigma.size() && sigma(r) > kRankTol * s1) ++r;

    // manipulability w = prod of the r leading singular values (= sqrt(det(Js Js^T)) when r = m)
    w = 1;
    for (Eigen::Index i = 0; i < r; ++i) w *= sigma(i);
    const double rho = w / reference_manipulability(m, r, w);

    // damping: by the manipulability ratio (tutorial's mu), and by the conditioning so that
    // the inverse stays bounded even at a first step taken next to a singularity
    const double mu = params_.mu;
    const double l0 = params_.lambda0;
    const double lam_ratio = rho < mu ? l0 * s1 * s1 * (1 - rho / mu) * (1 - rho / mu) : 0.0;
    const double t = (sigma(r - 1) / s1) * (sigma(r - 1) / s1);
    const double lam_cond = t < l0 ? l0 * s1 * s1 * (1 - t / l0) * (1 - t / l0) : 0.0;
    lam = std::max(lam_ratio, lam_cond);

    // gains sigma / (sigma^2 + lambda) up to the rank, zero beyond
    gain_.setZero(sigma.size());
    for (Eigen::Index i = 0; i < r; ++i) gain_(i) = sigma(i) / (sigma(i) * sigma(i) + lam);

    // task part in weighted coordinates: y = V diag(gain) U^T xdot
    tmp_k_.noalias() = u_.transpose() * xdot;
    tmp_k_.array() *= gain_.array();
    y_.noalias() = v_ * tmp_k_;

    // P = I - V_r V_r^T
    if (avoid) {
      const auto vr = v_.leftCols(r);
      tmp_k_.head(r).noalias() = vr.transpose() * grad_;
      grad_.noalias() -= vr * tmp_k_.head(r);
      y_.noalias() -= params_.gradient_step_size * grad_;
    }
  }

  // back to joint coordinates, then one common factor so no joint exceeds its speed limit
  result_.qdot = scale_.cwiseProduct(y_);
  double vs = 1;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double a = std::abs(result_.qdot(j));
    if (a > joints_.qdot_max(j)) vs = std::min(vs, joints_.qdot_max(j) / a);
  }
  result_.qdot *= vs;
  if (!result_.qdot.allFinite()) return fail(SriStatus::NonFiniteResult, n);

  tmp_m_.noalias() = J * result_.qdot;
  result_.manipulability = w;
  result_.lambda = lam;
  result_.velocity_scale = vs;
  result_.rate = tmp_m_.norm();
  result_.rank = static_cast<int>(r);
  return result_;
}

double SriController::reference_with(Eigen::Index rows, Eigen::Index rank, double w) const {
  // a different task (rows) or rank is a different manipulability: the reference starts over
  return rows != last_rows_ || rank != last_rank_ ? w : std::max(w_ref_, w);
}

double SriController::reference_manipulability(Eigen::Index rows, Eigen::Index rank, double w) {
  w_ref_ = reference_with(rows, rank, w);
  last_rows_ = rows;
  last_rank_ = rank;
  return w_ref_;
}

bool SriController::solve_well_conditioned(const Eigen::Ref<const Eigen::VectorXd>& xdot, bool avoid, double& w,
                                           Eigen::Index& r) {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  // the smaller Gram matrix: G = Js Js^T (m x m) with at least as many DOFs as rows, else
  // G = Js^T Js (n x n); either has the squared singular values of Js
  const bool wide = m <= n;
  const Eigen::Index k = wide ? m : n;
  if (k > kFastMaxRows) return false;
  if (wide) gram_.noalias() = js_.lazyProduct(js_.transpose());
  else gram_.noalias() = js_.transpose().lazyProduct(js_);
  // sigma_k^2 / sigma_1^2 >= c certainly when G - c |G|_inf I is positive definite
  // (|G|_inf >= sigma_1^2): then there is no conditioning damping, and the rank is k
  const double c = std::max(params_.lambda0, kFastMinConditioning);
  shifted_ = gram_;
  shifted_.diagonal().array() -= c * gram_.cwiseAbs().rowwise().sum().maxCoeff();
  if (shifted_llt_.compute(shifted_).info() != Eigen::Success) return false;
  if (llt_.compute(gram_).info() != Eigen::Success) return false;
  // w = sqrt(det G) = prod of L's diagonal
  double wk = 1;
  for (Eigen::Index i = 0; i < k; ++i) wk *= llt_.matrixLLT()(i, i);
  // damping by the manipulability ratio needs sigma_1: left to the SVD
  if (wk / reference_with(m, k, wk) < params_.mu) return false;
  reference_manipulability(m, k, wk);
  w = wk;
  r = k;
  if (wide) {
    // y = Js^T G^-1 xdot, the pseudo-inverse; P = I - Js^T G^-1 Js
    small_ = xdot;
    llt_.solveInPlace(small_);
    y_.noalias() = js_.transpose() * small_;
    if (avoid) {
      small_.noalias() = js_ * grad_;
      llt_.solveInPlace(small_);
      grad_.noalias() -= js_.transpose() * small_;
      y_.noalias() -= params_.gradient_step_size * grad_;
    }
  } else {
    // y = G^-1 Js^T xdot, least squares; every direction of the DOFs moves a tool (P = 0), so
    // there is no null space for joint-limit avoidance
    small_.noalias() = js_.transpose() * xdot;
    llt_.solveInPlace(small_);
    y_ = small_;
  }
  return true;
}

void SriController::decompose() {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  // Hestenes: rotate pairs of columns of G = A^T W until all are orthogonal; then
  // A = W diag(|g_i|) (g_i / |g_i|)^T. A is Js, or Js^T when there are fewer DOFs than rows, so
  // that G has k = min(m, n) columns: more columns than their length could not all be
  // orthogonal, and the extra ones would be rotated as rounding noise for many sweeps. The
  // Jacobian moves little per step, so starting from the last W a few sweeps finish it (from the
  // identity it takes about six). Columns are contiguous and their squared norms are kept up to
  // date while rotating, so a pair that is already orthogonal costs one dot product.
  const bool wide = m <= n;
  const Eigen::Index k = wide ? m : n, len = wide ? n : m;
  if (w_.rows() != k) w_.setIdentity(k, k);
  if (wide) g_.noalias() = js_.transpose() * w_;
  else g_.noalias() = js_ * w_;
  norm2_.resize(k);
  for (Eigen::Index i = 0; i < k; ++i) norm2_(i) = g_.col(i).squaredNorm();
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool rotated = false;
    for (Eigen::Index i = 0; i + 1 < k; ++i) {
      double* gi = g_.col(i).data();
      for (Eigen::Index j = i + 1; j < k; ++j) {
        double* gj = g_.col(j).data();
        double c = 0;
        for (Eigen::Index r = 0; r < len; ++r) c += gi[r] * gj[r];
        const double a = norm2_(i), b = norm2_(j);
        // (overflowing a b means no rotation, as |c| > tol sqrt(a b) would)
        if (!(c * c > kOrthoTol * kOrthoTol * a * b)) continue;
        rotated = true;
        // the smaller root t of t^2 + 2 zeta t - 1 = 0, zeta = (b - a) / 2c, zeroes the pair's
        // inner product. Warm-started rotations are small: there t = t0 (1 - t0^2), t0 = c / (b - a),
        // and cos = 1 - t^2/2 + 3t^4/8 are exact to rounding, and save the square roots.
        double t, cs;
        const double d = b - a;
        if (std::abs(d) > 1e4 * std::abs(c)) {
          const double t0 = c / d;
          t = t0 * (1 - t0 * t0);
          const double t2 = t * t;
          cs = 1 - t2 * (0.5 - 0.375 * t2);
        } else {
          const double zeta = d / (2 * c);
          t = (zeta >= 0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
          cs = 1 / std::sqrt(1 + t * t);
        }
        const double sn = cs * t;
        double na = 0, nb = 0;
        for (Eigen::Index r = 0; r < len; ++r) {
          const double p = gi[r], q = gj[r];
          gi[r] = cs * p - sn * q;
          gj[r] = sn * p + cs * q;
          na += gi[r] * gi[r];
          nb += gj[r] * gj[r];
        }
        norm2_(i) = na;
        norm2_(j) = nb;
        double* wi = w_.col(i).data();
        double* wj = w_.col(j).data();
        for (Eigen::Index r = 0; r < k; ++r) {
          const double p = wi[r], q = wj[r];
          wi[r] = cs * p - sn * q;
          wj[r] = sn * p + cs * q;
        }
      }
    }
    if (!rotated) break;
  }
  order_.resize(static_cast<std::size_t>(k));
  for (Eigen::Index i = 0; i < k; ++i) order_[static_cast<std::size_t>(i)] = i;
  std::sort(order_.begin(), order_.end(), [&](Eigen::Index x, Eigen::Index y) {
    return norm2_(x) > norm2_(y) || (norm2_(x) == norm2_(y) && x < y);
  });
  sigma_.resize(k);
  u_.resize(m, k);
  v_.resize(n, k);
  // Js = U diag(sigma) V^T: U = W, V = G / sigma for A = Js; the other way round for A = Js^T
  auto& rotations = wide ? u_ : v_;
  auto& normalized = wide ? v_ : u_;
  for (Eigen::Index i = 0; i < k; ++i) {
    const Eigen::Index c = order_[static_cast<std::size_t>(i)];
    sigma_(i) = std::sqrt(norm2_(c));
    rotations.col(i) = w_.col(c);
    if (sigma_(i) > 0) normalized.col(i) = g_.col(c) / sigma_(i);
    else normalized.col(i).setZero();
  }
}

void joint_limit_gradient(const Eigen::Ref<const Eigen::VectorXd>& q, const SriJoints& joints,
                          Eigen::Ref<Eigen::VectorXd> grad) {
  assert(q.size() == joints.lower.size() && grad.size() == q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    if (!joints.limited[static_cast<std::size_t>(j)]) {
      grad(j) = 0;
      continue;
    }
    const double lo = joints.lower(j);
    const double hi = joints.upper(j);
    const double range = hi - lo;
    const double margin = 1e-3 * range;
    const double qc = std::clamp(q(j), lo + margin, hi - margin);
    const double a = hi - qc;
    const double b = qc - lo;
    // d/dq [range^2 / (4 a b)] with da/dq = -1, db/dq = 1
    grad(j) = range * range * (2 * qc - hi - lo) / (4 * a * a * b * b);
  }
}

bool StuckDetector::update(double rate, bool path_done) {
  if (path_done || !(rate < min_rate_)) {
    still_ = 0;
    return false;
  }
  if (still_ < window_) ++still_;
  return still_ >= window_;
}

}  // namespace d2k
