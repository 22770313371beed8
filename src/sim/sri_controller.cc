#include "d2k/sim/sri_controller.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include "sri_solver.h"

namespace d2k {
namespace {

// singular values below this fraction of the largest count as exact zeros
constexpr double kRankTol = 1e-9;
// one-sided Jacobi: columns count as orthogonal when their cosine is below this; at most this
// many sweeps (convergence is quadratic: from the identity a 6x6 takes about six)
constexpr double kOrthoTol = 1e-12;
constexpr int kMaxSweeps = 60;
// a column of the SVD's G whose norm falls below this fraction of the largest is rounding
// noise of a rank deficiency, far below kRankTol, and is set to zero (see decompose_sized)
constexpr double kNoiseColumn = 1e-11;
// the pseudo-inverse through a Gram matrix needs sigma_k^2 / sigma_1^2 at least this (rounding
// error grows with its inverse; below it the SVD takes over)
constexpr double kFastMinConditioning = 1e-4;

// the sigma_k^2 / sigma_1^2 the Gram path proves before it solves: lambda0 or that floor
double certified_conditioning(const SriParams& p) { return std::max(p.lambda0, kFastMinConditioning); }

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

// K x K matrices of the Gram path: column-major, leading dimension K, lower triangle used.
// Two matrices are factored side by side, entry (i, j) of both in one SSE2 pair, as
// L D L^T = A: L unit lower triangular, its strict lower triangle in place of A's, D on the
// diagonal, and D's reciprocals in inverse (K pairs). Unlike Cholesky's L L^T it takes no
// square roots, and one division a column, which are the latency of the factor and the
// solves. False unless every pivot of both is > 0 (a NaN fails too): A positive definite.
template <int K>
bool ldl_pair_in_place(Eigen::Array2d* a, Eigen::Array2d* inverse) {
#pragma GCC unroll 6
  for (int j = 0; j < K; ++j) {
    Eigen::Array2d v[K > 1 ? K - 1 : 1];  // L_jp D_p
#pragma GCC unroll 6
    for (int p = 0; p < j; ++p) v[p] = a[j + p * K] * a[p + p * K];
    Eigen::Array2d d = a[j + j * K];
#pragma GCC unroll 6
    for (int p = 0; p < j; ++p) d -= a[j + p * K] * v[p];
    if (!(d > 0.0).all()) return false;
    a[j + j * K] = d;
    inverse[j] = d.inverse();
#pragma GCC unroll 6
    for (int i = j + 1; i < K; ++i) {
      Eigen::Array2d x = a[i + j * K];
#pragma GCC unroll 6
      for (int p = 0; p < j; ++p) x -= a[i + p * K] * v[p];
      a[i + j * K] = x * inverse[j];
    }
  }
  return true;
}

// b = (L D L^T)^-1 b for two right-hand sides side by side (one SSE2 pair per row); l holds
// L's strict lower triangle, inverse D's reciprocals
template <int K>
void ldl_solve_pair(const double* l, const double* inverse, Eigen::Array2d* b) {
#pragma GCC unroll 6
  for (int i = 0; i < K; ++i) {
#pragma GCC unroll 6
    for (int p = 0; p < i; ++p) b[i] -= l[i + p * K] * b[p];
  }
#pragma GCC unroll 6
  for (int i = 0; i < K; ++i) b[i] *= inverse[i];
#pragma GCC unroll 6
  for (int i = K - 1; i >= 0; --i) {
#pragma GCC unroll 6
    for (int p = i + 1; p < K; ++p) b[i] -= l[p + i * K] * b[p];
  }
}

// the lower triangle of G = A A^T for A of K x cols (column-major), into gram (K x K, leading
// dimension K). Entries (2p, b) and (2p + 1, b) are summed in one SSE2 pair, so a column of A
// costs about half the operations; each entry is still summed over the columns in order.
template <int K>
void gram_lower(const double* a, Eigen::Index cols, double* gram) {
  constexpr int P = (K + 1) / 2;
  Eigen::Array2d acc[K][P];
#pragma GCC unroll 6
  for (int b = 0; b < K; ++b) {
#pragma GCC unroll 3
    for (int p = 0; p < P; ++p) acc[b][p].setZero();
  }
  for (Eigen::Index j = 0; j < cols; ++j) {
    const double* c = a + j * K;
    Eigen::Array2d pair[P];
#pragma GCC unroll 3
    for (int p = 0; p < P; ++p) {
      pair[p] = 2 * p + 1 < K ? Eigen::Array2d(Eigen::Map<const Eigen::Array2d>(c + 2 * p))
                              : Eigen::Array2d(c[2 * p], 0.0);
    }
#pragma GCC unroll 6
    for (int b = 0; b < K; ++b) {
#pragma GCC unroll 3
      for (int p = b / 2; p < P; ++p) acc[b][p] += pair[p] * c[b];
    }
  }
#pragma GCC unroll 6
  for (int b = 0; b < K; ++b) {
#pragma GCC unroll 6
    for (int r = b; r < K; ++r) gram[r + b * K] = acc[b][r / 2](r % 2);
  }
}

// a column of Len entries, Len known when compiling: Eigen works on it in SSE2 pairs
template <int Len>
using Fixed = Eigen::Matrix<double, Len, 1>;

// a . b over len entries; Len > 0 is len known when compiling
template <int Len = 0>
double dot(const double* a, const double* b, Eigen::Index len) {
  if constexpr (Len > 0) {
    return Eigen::Map<const Fixed<Len>>(a).dot(Eigen::Map<const Fixed<Len>>(b));
  } else {
    double x = 0;
    for (Eigen::Index i = 0; i < len; ++i) x += a[i] * b[i];
    return x;
  }
}

// y += alpha x over len entries (Len as for dot)
template <int Len>
void add_scaled(double alpha, const double* x, double* y, Eigen::Index len) {
  if constexpr (Len > 0) {
    Eigen::Map<Fixed<Len>>(y) += alpha * Eigen::Map<const Fixed<Len>>(x);
  } else {
    for (Eigen::Index i = 0; i < len; ++i) y[i] += alpha * x[i];
  }
}

// (x, y) = (c x - s y, s x + c y) over len entries (Len as for dot)
template <int Len>
void rotate(double* x, double* y, Eigen::Index len, double c, double s) {
  if constexpr (Len > 0) {
    Eigen::Map<Fixed<Len>> mx(x), my(y);
    const Fixed<Len> old_x = mx;
    mx = c * old_x - s * my;
    my = s * old_x + c * my;
  } else {
    for (Eigen::Index r = 0; r < len; ++r) {
      const double p = x[r], q = y[r];
      x[r] = c * p - s * q;
      y[r] = s * p + c * q;
    }
  }
}

// the dimension known when compiling of sizes a and b (0 = not known), min or max of them
constexpr int known_min(int a, int b) { return a > 0 && b > 0 ? std::min(a, b) : 0; }
constexpr int known_max(int a, int b) { return a > 0 && b > 0 ? std::max(a, b) : 0; }

}  // namespace

std::vector<JacobiPair> jacobi_rounds(Eigen::Index k) {
  // the circle method: column 0 stays, the others (and, for odd k, a stand-in k that sits out
  // whoever it meets) turn one place a round; the p-th from the front meets the p-th from the back
  const Eigen::Index even = k + k % 2;
  std::vector<Eigen::Index> seat(static_cast<std::size_t>(even));
  for (Eigen::Index i = 0; i < even; ++i) seat[static_cast<std::size_t>(i)] = i;
  std::vector<JacobiPair> pairs;
  for (Eigen::Index round = 0; round + 1 < even; ++round) {
    for (Eigen::Index p = 0; p < even / 2; ++p) {
      const Eigen::Index a = seat[static_cast<std::size_t>(p)], b = seat[static_cast<std::size_t>(even - 1 - p)];
      if (a < k && b < k) pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::rotate(seat.begin() + 1, seat.end() - 1, seat.end());
  }
  return pairs;
}

namespace {

// one joint's term of joint_limit_gradient
double limit_gradient(double q, double lo, double hi) {
  const double range = hi - lo;
  const double margin = 1e-3 * range;
  const double qc = std::clamp(q, lo + margin, hi - margin);
  const double ab = (hi - qc) * (qc - lo);
  // d/dq [range^2 / (4 a b)] with a = hi - q, b = q - lo
  return range * range * (2 * qc - hi - lo) / (4 * ab * ab);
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

SriSolver::SriSolver(const SriParams& params, SriJoints joints, const SriCosts& costs)
    : params_(params), joints_(std::move(joints)), costs_(costs) {
  setup_status_ = check_params(params_);
  if (setup_status_ == SriStatus::Ok) setup_status_ = check_joints(joints_);
  if (setup_status_ == SriStatus::Ok) setup_status_ = check_costs(costs_);
  set_mode(mode_);
  for (std::size_t j = 0; j < joints_.limited.size(); ++j) {
    if (joints_.limited[j]) limited_.push_back(static_cast<Eigen::Index>(j));
  }
}

void SriSolver::set_mode(SriMode m) {
  mode_ = m;
  w_ref_ = 0;
  // the column scales 1/sqrt(cost) of this mode, once instead of every step
  const double chain_cost = m == SriMode::Normal ? costs_.sim_chain : costs_.chain;
  const double base_cost = m == SriMode::Normal ? costs_.base : 1.0;
  const double base_scale = 1.0 / std::sqrt(base_cost), chain_scale = 1.0 / std::sqrt(chain_cost);
  const std::size_t n = joints_.is_base.size();
  mode_scale_.resize(static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    const bool base = joints_.is_base[j];
    mode_scale_(static_cast<Eigen::Index>(j)) =
        m == SriMode::FindBasePose && !base ? 0.0 : base ? base_scale : chain_scale;
  }
}

const SriResult& SriSolver::fail(SriStatus s, Eigen::Index n) {
  still(n);
  result_.status = s;
  return result_;
}

const SriResult& SriSolver::still(Eigen::Index n) {
  result_.qdot.setZero(n);
  result_.manipulability = 0;
  result_.lambda = 0;
  result_.velocity_scale = 1;
  result_.rate = 0;
  result_.rank = 0;
  result_.status = SriStatus::Ok;
  return result_;
}

const SriResult& SriSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& xdot,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  // one end effector (6 rows) on a 6-DOF arm, on a redundant 7-DOF one (as common in
  // synthesis as in industry), and on any other number of DOFs, get loops of a size known when
  // compiling
  if (J.rows() == 6 && J.cols() == 6) return solve_sized<6, 6>(J, xdot, q);
  if (J.rows() == 6 && J.cols() == 7) return solve_sized<6, 7>(J, xdot, q);
  if (J.rows() == 6) return solve_sized<6, 0>(J, xdot, q);
  return solve_sized<0, 0>(J, xdot, q);
}

template <int M, int N>
const SriResult& SriSolver::solve_sized(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                        const Eigen::Ref<const Eigen::VectorXd>& xdot,
                                        const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Index n = N > 0 ? N : J.cols();
  const Eigen::Index m = M > 0 ? M : J.rows();
  if (setup_status_ != SriStatus::Ok) return fail(setup_status_, n);
  if (n != joints_.lower.size() || q.size() != n || xdot.size() != m) {
    return fail(SriStatus::BadDimensions, n);
  }
  const Eigen::Index active = weigh_columns<M, N>(J, xdot, q);
  if (active < 0) return fail(SriStatus::NonFiniteInput, n);
  if (active == 0 || m == 0) return still(n);
  const bool avoid = avoids_limits(q);

  double w = 0, lam = 0;
  Eigen::Index r = 0;
  // next to a step whose conditioning was well below the Gram path's certificate, this one's
  // is too (the Jacobian moves little per step): the SVD, which it would come to, starts at once
  const bool try_gram = last_conditioning_ >= 0.25 * certified_conditioning(params_);
  if (try_gram && solve_well_conditioned<M, N>(xdot.data(), avoid, w, r)) {
    last_conditioning_ = 1;
  } else if (!solve_by_svd<M, N>(xdot.data(), avoid, w, lam, r)) {
    return still(n);
  }
  double vs = 1;
  if (!joint_velocities(n, vs)) return fail(SriStatus::NonFiniteResult, n);
  result_.manipulability = w;
  result_.lambda = lam;
  result_.velocity_scale = vs;
  result_.rate = task_rate<M>(J);
  result_.rank = static_cast<int>(r);
  result_.status = SriStatus::Ok;
  return result_;
}

// column weights: inactive DOFs (mode, or no effect on any end effector with a path) get 0.
// One pass over J finds its zero columns and fills Js = J S. The sum of all |entries| of J,
// xdot and q is finite exactly when every entry is, unless it overflows: only then are the
// entries looked at one by one. Returns the number of active columns, -1 for a non-finite input
template <int M, int N>
Eigen::Index SriSolver::weigh_columns(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& xdot,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Index n = N > 0 ? N : J.cols();
  const Eigen::Index m = M > 0 ? M : J.rows();
  scale_.resize(n);
  js_.resize(m, n);
  const double* jd = J.data();
  const Eigen::Index stride = J.outerStride();
  double* js = js_.data();
  Eigen::Index active = 0;
  double total = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double s = mode_scale_(j);
    const double* col = jd + j * stride;
    double magnitude = 0;
    if constexpr (M > 0) {
      const Eigen::Map<const Fixed<M>> c(col);
      magnitude = c.cwiseAbs().sum();
      Eigen::Map<Fixed<M>>(js + j * m) = c * s;
    } else {
      for (Eigen::Index i = 0; i < m; ++i) {
        magnitude += std::abs(col[i]);
        js[i + j * m] = col[i] * s;  // a zero column stays zero
      }
    }
    total += magnitude;
    const double kept = magnitude == 0 ? 0.0 : s;
    scale_(j) = kept;
    active += kept != 0;
  }
  for (Eigen::Index i = 0; i < m; ++i) total += std::abs(xdot(i));
  for (Eigen::Index j = 0; j < n; ++j) total += std::abs(q(j));
  if (!std::isfinite(total) && !(J.allFinite() && xdot.allFinite() && q.allFinite())) return -1;
  return active;
}

// null-space joint-limit avoidance wants y -= k P S grad H (P: projector onto the null space
// of Js): whether |grad H| over the limited, active joints (as joint_limit_gradient) calls for
// it; grad_ holds S grad H (used only when avoiding)
bool SriSolver::avoids_limits(const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (!(params_.do_gradient_descent & 1) || !(params_.gradient_step_size > 0)) return false;
  grad_.setZero(q.size());
  double norm2 = 0;
  for (const Eigen::Index j : limited_) {
    if (scale_(j) == 0) continue;
    const double g = limit_gradient(q(j), joints_.lower(j), joints_.upper(j));
    norm2 += g * g;
    grad_(j) = g * scale_(j);
  }
  return std::sqrt(norm2) > params_.ignore_limit_thresh;
}

// the damped least-squares step through the SVD of Js: y_ (with the null-space term), w, the
// damping and the rank; false when Js is zero
template <int M, int N>
bool SriSolver::solve_by_svd(const double* xdot, bool avoid, double& w, double& lam, Eigen::Index& r) {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  // weighted Jacobian Js = U diag(sigma) V^T, singular values in decreasing order
  decompose<M, N>();
  const auto& sigma = sigma_;
  const double s1 = sigma(0);
  if (!(s1 > 0)) return false;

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
  last_conditioning_ = r < sigma.size() ? 0.0 : t;

  // task part in weighted coordinates: y = V_r diag(sigma / (sigma^2 + lambda)) U_r^T xdot.
  // With A = Js (m <= n): U_i = w_i, V_i = g_i / sigma_i; with A = Js^T the other way round,
  // so either way the i-th term is g_i (g_i or w_i . xdot) / (sigma_i^2 + lambda) or
  // w_i (g_i . xdot) / (sigma_i^2 + lambda)
  const bool wide = m <= n;
  const Eigen::Index len = g_.rows(), k = w_.rows();
  // (the columns of V, g_i or w_i, have n entries)
  y_.setZero(n);
  for (Eigen::Index i = 0; i < r; ++i) {
    const Eigen::Index c = order_[static_cast<std::size_t>(i)];
    const double* gc = g_.data() + c * len;
    const double* wc = w_.data() + c * k;
    const double inv = 1 / (sigma(i) * sigma(i) + lam);
    if (wide) add_scaled<N>(dot<M>(wc, xdot, m) * inv, gc, y_.data(), n);
    else add_scaled<N>(dot<M>(gc, xdot, m) * inv, wc, y_.data(), n);
  }
  if (avoid) avoid_limits_in_null_space<N>(r, wide);
  return true;
}

// y -= k P S grad H with P = I - V_r V_r^T
template <int N>
void SriSolver::avoid_limits_in_null_space(Eigen::Index r, bool wide) {
  const Eigen::Index n = y_.size(), len = g_.rows(), k = w_.rows();
  const auto& sigma = sigma_;
  tmp_k_.resize(r);
  for (Eigen::Index i = 0; i < r; ++i) {
    const Eigen::Index c = order_[static_cast<std::size_t>(i)];
    tmp_k_(i) = wide ? dot<N>(g_.data() + c * len, grad_.data(), n) / (sigma(i) * sigma(i))
                     : dot<N>(w_.data() + c * k, grad_.data(), n);
  }
  for (Eigen::Index i = 0; i < r; ++i) {
    const Eigen::Index c = order_[static_cast<std::size_t>(i)];
    add_scaled<N>(-tmp_k_(i), wide ? g_.data() + c * len : w_.data() + c * k, grad_.data(), n);
  }
  add_scaled<N>(-params_.gradient_step_size, grad_.data(), y_.data(), n);
}

// back to joint coordinates, then one common factor vs so no joint exceeds its speed limit;
// false when the result overflowed
bool SriSolver::joint_velocities(Eigen::Index n, double& vs) {
  result_.qdot.resize(n);
  double* qdot = result_.qdot.data();
  const double* qdot_max = joints_.qdot_max.data();
  vs = 1;
  for (Eigen::Index j = 0; j < n; ++j) {
    const double v = scale_(j) * y_(j);
    qdot[j] = v;
    const double a = std::abs(v);
    if (a > qdot_max[j]) vs = std::min(vs, qdot_max[j] / a);
  }
  double non_finite = 0;  // x * 0 is 0 for a finite x, NaN otherwise
  for (Eigen::Index j = 0; j < n; ++j) {
    qdot[j] *= vs;
    non_finite += qdot[j] * 0.0;
  }
  return non_finite == 0;
}

// rate = |J qdot|
template <int M>
double SriSolver::task_rate(const Eigen::Ref<const Eigen::MatrixXd>& J) {
  const Eigen::Index n = J.cols(), m = M > 0 ? M : J.rows();
  const double* jd = J.data();
  const Eigen::Index stride = J.outerStride();
  const double* qdot = result_.qdot.data();
  double rate2 = 0;
  if constexpr (M > 0) {
    Fixed<M> jq = Fixed<M>::Zero();
    for (Eigen::Index j = 0; j < n; ++j) jq += Eigen::Map<const Fixed<M>>(jd + j * stride) * qdot[j];
    rate2 = jq.squaredNorm();
  } else {
    tmp_m_.setZero(m);
    double* jq = tmp_m_.data();
    for (Eigen::Index j = 0; j < n; ++j) {
      const double* col = jd + j * stride;
      const double v = qdot[j];
      for (Eigen::Index i = 0; i < m; ++i) jq[i] += col[i] * v;
    }
    rate2 = dot(jq, jq, m);
  }
  return std::sqrt(rate2);
}

double SriSolver::reference_with(Eigen::Index rows, Eigen::Index rank, double w) const {
  // a different task (rows) or rank is a different manipulability: the reference starts over
  return rows != last_rows_ || rank != last_rank_ ? w : std::max(w_ref_, w);
}

double SriSolver::reference_manipulability(Eigen::Index rows, Eigen::Index rank, double w) {
  w_ref_ = reference_with(rows, rank, w);
  last_rows_ = rows;
  last_rank_ = rank;
  return w_ref_;
}

template <int M, int N>
bool SriSolver::solve_well_conditioned(const double* xdot, bool avoid, double& w, Eigen::Index& r) {
  constexpr int kKnown = known_min(M, N);
  if constexpr (kKnown > 0 && kKnown <= kFastMaxRows) {
    return solve_gram<kKnown, known_max(M, N)>(xdot, avoid, w, r);
  } else {
    switch (std::min(js_.rows(), js_.cols())) {
      case 1: return solve_gram<1, 0>(xdot, avoid, w, r);
      case 2: return solve_gram<2, 0>(xdot, avoid, w, r);
      case 3: return solve_gram<3, 0>(xdot, avoid, w, r);
      case 4: return solve_gram<4, 0>(xdot, avoid, w, r);
      case 5: return solve_gram<5, 0>(xdot, avoid, w, r);
      case 6: return solve_gram<6, 0>(xdot, avoid, w, r);
      default: return false;
    }
  }
}

template <int K, int Len>
bool SriSolver::solve_gram(const double* xdot, bool avoid, double& w, Eigen::Index& r) {
  static_assert(K >= 1 && K <= kFastMaxRows, "the Gram path is for one end effector");
  const Eigen::Index m = js_.rows();
  double l[K * K], inverse[K];
  if (!factor_gram<K, Len>(l, inverse)) return false;
  // w = sqrt(det G) = prod of sqrt(D_i) (a root each, so the product cannot overflow before w does)
  double wk = 1;
  for (int i = 0; i < K; ++i) wk *= std::sqrt(l[i + i * K]);
  // damping by the manipulability ratio needs sigma_1: left to the SVD
  if (wk / reference_with(m, K, wk) < params_.mu) return false;
  reference_manipulability(m, K, wk);
  w = wk;
  r = K;
  solve_by_factor<K, Len>(l, inverse, xdot, avoid);
  return true;
}

// the smaller Gram matrix: G = Js Js^T (m x m) with at least as many DOFs as rows, else
// G = Js^T Js (n x n); either has the squared singular values of Js. Its L D L^T factor (lower
// triangle of l, with D on its diagonal, and 1 / D in inverse) when Js is certainly well
// conditioned: sigma_k^2 / sigma_1^2 >= c when G - c |G|_inf I is positive definite
// (|G|_inf >= sigma_1^2); then there is no conditioning damping, and the rank is k. Both
// factors at once: the shifted G in the first of each pair, G in the second. False otherwise
template <int K, int Len>
bool SriSolver::factor_gram(double* l, double* inverse) {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  const Eigen::Index len = Len > 0 ? Len : std::max(m, n);
  assert(std::min(m, n) == K && std::max(m, n) == len);
  const double* js = js_.data();
  double* const gram = l;
  if (m <= n) {
    gram_lower<K>(js, len, gram);
  } else {
    for (int b = 0; b < K; ++b) {
      for (int a = b; a < K; ++a) gram[a + b * K] = dot<Len>(js + a * len, js + b * len, len);
    }
  }
  double norm_inf = 0;
  for (int a = 0; a < K; ++a) {
    double row = 0;
    for (int b = 0; b < K; ++b) row += std::abs(b <= a ? gram[a + b * K] : gram[b + a * K]);
    norm_inf = std::max(norm_inf, row);
  }
  const double shift = certified_conditioning(params_) * norm_inf;
  Eigen::Array2d pairs[K * K];
  for (int b = 0; b < K; ++b) {
    for (int a = b; a < K; ++a) pairs[a + b * K] = Eigen::Array2d(gram[a + b * K] - (a == b ? shift : 0.0), gram[a + b * K]);
  }
  Eigen::Array2d inverse_pairs[K];
  if (!ldl_pair_in_place<K>(pairs, inverse_pairs)) return false;
  for (int b = 0; b < K; ++b) {
    for (int a = b; a < K; ++a) l[a + b * K] = pairs[a + b * K](1);
    inverse[b] = inverse_pairs[b](1);
  }
  return true;
}

// y_ from the factor of G: right-hand sides in pairs, xdot (or Js^T xdot) first, Js S grad H second
template <int K, int Len>
void SriSolver::solve_by_factor(const double* l, const double* inverse, const double* xdot, bool avoid) {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  const Eigen::Index len = Len > 0 ? Len : std::max(m, n);
  const double* js = js_.data();
  y_.resize(n);
  Eigen::Array2d z[K];
  if (m <= n) {
    // y = Js^T G^-1 xdot, the pseudo-inverse; P = I - Js^T G^-1 Js
    for (int a = 0; a < K; ++a) z[a] = Eigen::Array2d(xdot[a], 0.0);
    if (avoid) {
      Fixed<K> js_grad = Fixed<K>::Zero();
      for (Eigen::Index j = 0; j < len; ++j) js_grad += Eigen::Map<const Fixed<K>>(js + j * K) * grad_(j);
      for (int a = 0; a < K; ++a) z[a](1) = js_grad(a);
    }
    ldl_solve_pair<K>(l, inverse, z);
    if (avoid) {
      // y = Js^T z_task - step (grad - Js^T z_null) = Js^T (z_task + step z_null) - step grad
      const double step = params_.gradient_step_size;
      double both[K];
      for (int a = 0; a < K; ++a) both[a] = z[a](0) + step * z[a](1);
      for (Eigen::Index j = 0; j < len; ++j) y_(j) = dot<K>(js + j * K, both, K) - step * grad_(j);
    } else {
      double task[K];
      for (int a = 0; a < K; ++a) task[a] = z[a](0);
      for (Eigen::Index j = 0; j < len; ++j) y_(j) = dot<K>(js + j * K, task, K);
    }
  } else {
    // y = G^-1 Js^T xdot, least squares; every direction of the DOFs moves a tool (P = 0), so
    // there is no null space for joint-limit avoidance
    for (int a = 0; a < K; ++a) z[a] = Eigen::Array2d(dot<Len>(js + a * len, xdot, len), 0.0);
    ldl_solve_pair<K>(l, inverse, z);
    for (int a = 0; a < K; ++a) y_(a) = z[a](0);
  }
}

template <int M, int N>
void SriSolver::decompose() {
  constexpr int kKnown = known_min(M, N);
  if constexpr (kKnown > 0) {
    decompose_sized<kKnown, known_max(M, N)>();
  } else {
    switch (std::min(js_.rows(), js_.cols())) {
      case 1: return decompose_sized<1, 0>();
      case 2: return decompose_sized<2, 0>();
      case 3: return decompose_sized<3, 0>();
      case 4: return decompose_sized<4, 0>();
      case 5: return decompose_sized<5, 0>();
      case 6: return decompose_sized<6, 0>();
      default: return decompose_sized<0, 0>();
    }
  }
}

template <int K, int Len>
void SriSolver::decompose_sized() {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  // Hestenes: rotate pairs of columns of G = A^T W until all are orthogonal; then
  // A = W diag(|g_i|) (g_i / |g_i|)^T. A is Js, or Js^T when there are fewer DOFs than rows, so
  // that G has k = min(m, n) columns: more columns than their length could not all be
  // orthogonal, and the extra ones would be rotated as rounding noise for many sweeps. The
  // Jacobian moves little per step, so starting from the last W a few sweeps finish it (from the
  // identity it takes about six). Columns are contiguous and their squared norms are kept up to
  // date while rotating, so a pair that is already orthogonal costs one dot product.
  const Eigen::Index k = K > 0 ? K : std::min(m, n);
  assert(std::min(m, n) == k && std::max(m, n) == (Len > 0 ? Len : std::max(m, n)));
  if (w_.rows() != k) w_.setIdentity(k, k);
  start_columns<K, Len>();
  // a sweep visits every pair once, in rounds of pairs that share no column (jacobi_rounds): a
  // round's rotations are independent, so their chains of a dot product, a division and square
  // roots run side by side instead of each waiting for the one before
  if (round_k_ != k) {
    round_pairs_ = jacobi_rounds(k);
    round_k_ = k;
  }
  turns_.resize(static_cast<std::size_t>(k / 2));
  for (int sweep = 0; sweep < kMaxSweeps && k / 2 > 0; ++sweep) {
    if (!jacobi_sweep<K, Len>()) break;
  }
  sort_singular_values();
}

// G = Js^T W (Js W with fewer DOFs than rows) and the squared norms of its columns
template <int K, int Len>
void SriSolver::start_columns() {
  const Eigen::Index m = js_.rows(), n = js_.cols();
  const bool wide = m <= n;
  const Eigen::Index k = K > 0 ? K : std::min(m, n), len = Len > 0 ? Len : std::max(m, n);
  g_.resize(len, k);
  norm2_.resize(k);
  const double* js = js_.data();
  for (Eigen::Index i = 0; i < k; ++i) {
    double* gi = g_.data() + i * len;
    const double* wi = w_.data() + i * k;
    if (wide) {
      // g_i = Js^T w_i: one dot product per DOF (Js is k x len)
      for (Eigen::Index j = 0; j < len; ++j) gi[j] = dot<K>(js + j * k, wi, k);
    } else {
      // g_i = Js w_i (Js is len x k)
      for (Eigen::Index a = 0; a < len; ++a) gi[a] = 0;
      for (Eigen::Index b = 0; b < k; ++b) {
        const double x = wi[b];
        const double* col = js + b * len;
        for (Eigen::Index a = 0; a < len; ++a) gi[a] += col[a] * x;
      }
    }
    norm2_[i] = dot<Len>(gi, gi, len);
  }
}

namespace {

// the rotation that zeroes the inner product c of two columns of squared norms a and b: the
// smaller root t of t^2 + 2 zeta t - 1 = 0, zeta = (b - a) / 2c. Warm-started rotations are
// small: there t = t0 (1 - t0^2), t0 = c / (b - a), and cos = 1 - t^2/2 + 3t^4/8 are exact to
// rounding, and save the square roots.
void jacobi_turn(double c, double a, double b, double& cs, double& sn) {
  double t;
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
  sn = cs * t;
}

}  // namespace

// one sweep over every pair of columns; false when no pair needed a rotation
template <int K, int Len>
bool SriSolver::jacobi_sweep() {
  const Eigen::Index k = K > 0 ? K : g_.cols(), len = Len > 0 ? Len : g_.rows();
  double* const g = g_.data();
  double* const wm = w_.data();
  double* const norm2 = norm2_.data();
  const std::size_t per_round = turns_.size();
  bool rotated = false;
  // A column of G = A^T W has norm |A^T w_i| >= sigma_k, so one below kNoiseColumn times the
  // largest (<= sigma_1) exists only when sigma_k < 1e-11 sigma_1: a rank deficiency, whose
  // singular values count as exact zeros anyway. Such a column is rounding noise; set to zero
  // (a change of Js of that size) it is done with. Rotated, it came back as new noise nearly
  // parallel to a signal column, for another eight or ten sweeps until it underflowed.
  double largest = 0;
  for (Eigen::Index i = 0; i < k; ++i) largest = std::max(largest, norm2[i]);
  for (Eigen::Index i = 0; i < k; ++i) {
    if (norm2[i] == 0 || !(norm2[i] < kNoiseColumn * kNoiseColumn * largest)) continue;
    for (Eigen::Index a = 0; a < len; ++a) g[a + i * len] = 0;
    norm2[i] = 0;
  }
  for (std::size_t first = 0; first < round_pairs_.size(); first += per_round) {
    const JacobiPair* pairs = round_pairs_.data() + first;
    for (std::size_t p = 0; p < per_round; ++p) {
      const Eigen::Index i = pairs[p].first, j = pairs[p].second;
      const double c = dot<Len>(g + i * len, g + j * len, len);
      const double a = norm2[i], b = norm2[j];
      // (overflowing a b means no rotation, as |c| > tol sqrt(a b) would)
      JacobiTurn& turn = turns_[p];
      turn.on = c * c > kOrthoTol * kOrthoTol * a * b;
      if (turn.on) jacobi_turn(c, a, b, turn.cs, turn.sn);
    }
    for (std::size_t p = 0; p < per_round; ++p) {
      const JacobiTurn& turn = turns_[p];
      if (!turn.on) continue;
      rotated = true;
      const Eigen::Index i = pairs[p].first, j = pairs[p].second;
      double* gi = g + i * len;
      double* gj = g + j * len;
      rotate<Len>(gi, gj, len, turn.cs, turn.sn);
      norm2[i] = dot<Len>(gi, gi, len);
      norm2[j] = dot<Len>(gj, gj, len);
      rotate<K>(wm + i * k, wm + j * k, k, turn.cs, turn.sn);
    }
  }
  return rotated;
}

// columns by decreasing norm, ties in index order (insertion: k is small), and sigma_
void SriSolver::sort_singular_values() {
  const Eigen::Index k = norm2_.size();
  const double* norm2 = norm2_.data();
  order_.resize(static_cast<std::size_t>(k));
  for (Eigen::Index i = 0; i < k; ++i) {
    std::size_t p = static_cast<std::size_t>(i);
    while (p > 0 && norm2[order_[p - 1]] < norm2[i]) {
      order_[p] = order_[p - 1];
      --p;
    }
    order_[p] = i;
  }
  sigma_.resize(k);
  for (Eigen::Index i = 0; i < k; ++i) sigma_(i) = std::sqrt(norm2[order_[static_cast<std::size_t>(i)]]);
}

void joint_limit_gradient(const Eigen::Ref<const Eigen::VectorXd>& q, const SriJoints& joints,
                          Eigen::Ref<Eigen::VectorXd> grad) {
  assert(q.size() == joints.lower.size() && grad.size() == q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    grad(j) = joints.limited[static_cast<std::size_t>(j)] ? limit_gradient(q(j), joints.lower(j), joints.upper(j)) : 0.0;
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

SriController::SriController(const SriParams& params, SriJoints joints, const SriCosts& costs)
    : solver_(std::make_unique<SriSolver>(params, std::move(joints), costs)) {}
SriController::~SriController() = default;
SriController::SriController(const SriController& other) : solver_(std::make_unique<SriSolver>(*other.solver_)) {}
SriController& SriController::operator=(const SriController& other) {
  *solver_ = *other.solver_;
  return *this;
}
SriController::SriController(SriController&&) noexcept = default;
SriController& SriController::operator=(SriController&&) noexcept = default;

const SriResult& SriController::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& xdot,
                                      const Eigen::Ref<const Eigen::VectorXd>& q) {
  return solver_->solve(J, xdot, q);
}
void SriController::set_mode(SriMode m) { solver_->set_mode(m); }
SriMode SriController::mode() const { return solver_->mode(); }
void SriController::reset() { solver_->reset(); }
const SriParams& SriController::params() const { return solver_->params(); }

}  // namespace d2k
