#include "d2k/sim/path.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace d2k {
namespace {

std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void require_positive(double x, const std::string& what) {
  if (!(x > 0) || !std::isfinite(x))
    throw std::invalid_argument("path: " + what + " must be positive and finite, found " + number(x));
}

// below this x, atan(x) = x (1 - x^2 / 3 + x^4 / 5) to double rounding (the next term,
// x^6 / 7, is under 2e-19 of it)
constexpr double small_angle_tangent = 1e-3;

// axis * angle of the shortest rotation taking `from` to `to` (both unit), in the
// coordinates both are expressed in: to = exp(result) * from
Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to) {
  Eigen::Quaterniond r = to * from.conjugate();
  if (r.w() < 0) r.coeffs() = -r.coeffs();
  // angle / sn = 2 atan(x) / sn with x = sn / w; for the small angles of a tracked
  // orientation by atan's series, which is exact to rounding there and needs no sqrt or atan2
  const double sn2 = r.vec().squaredNorm();
  const double w = r.w();
  if (sn2 < small_angle_tangent * small_angle_tangent * (w * w)) {
    const double inv_w = 1 / w;
    const double x2 = sn2 * (inv_w * inv_w);
    return r.vec() * (2 * inv_w * (1 - x2 * (1.0 / 3 - x2 * (1.0 / 5))));
  }
  const double sn = std::sqrt(sn2);
  if (sn == 0) return Eigen::Vector3d::Zero();
  return r.vec() * (2 * std::atan2(sn, w) / sn);
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return rotation_vector(a, b).norm();
}

// |v| <= bound for certain, without a sqrt: the squared norm is short of bound^2 by far more
// than rounding, so |v| computed in full could not exceed bound either
bool clearly_within(const Eigen::Vector3d& v, double bound) {
  return v.squaredNorm() < bound * bound * (1 - 1e-12);
}

// x moved towards goal by at most step (the acceleration bound of one step)
Eigen::Vector3d step_towards(const Eigen::Vector3d& x, const Eigen::Vector3d& goal, double step) {
  const Eigen::Vector3d delta = goal - x;
  if (clearly_within(delta, step)) return goal;
  const double n = delta.norm();
  return n > step ? Eigen::Vector3d(x + delta * (step / n)) : goal;
}

// x shortened to at most length cap
Eigen::Vector3d saturate(const Eigen::Vector3d& x, double cap) {
  if (clearly_within(x, cap)) return x;
  const double n = x.norm();
  return n > cap ? Eigen::Vector3d(x * (cap / n)) : x;
}

// inverse of braking_speed: the distance the braking steps from speed cover
double braking_distance(double speed, double max_acc, double dt) {
  const double steps = speed / (max_acc * dt);
  const double m = std::floor(steps);
  return max_acc * dt * dt * (m + 1) * (steps - m + m / 2);
}

// fastest speed at distance d from a pass-through point that, decelerating at most at max_acc,
// crosses the point with steps no longer than tol (so one step lands within tol of it)
double crossing_speed(double d, double tol, double max_acc, double dt) {
  return braking_speed(d + braking_distance(tol / dt, max_acc, dt), max_acc, dt);
}

// min(cap, braking_speed(distance, acc, dt)), without the formula beyond far
// (braking_cap_distance), where the cap holds anyway
double braking_limit(double distance, double cap, double far, double acc, double dt) {
  return distance > far ? cap : std::min(cap, braking_speed(distance, acc, dt));
}

}  // namespace

void validate(const PathSpec& spec) {
  if (spec.points.empty()) throw std::invalid_argument("path: expected at least one via point, found none");
  require_positive(spec.vel, "vel");
  require_positive(spec.omega, "omega");
  require_positive(spec.max_acc, "maxAcc");
  require_positive(spec.max_omega_dot, "maxOmegaDot");
  if (!std::isfinite(spec.ki_multiplier))
    throw std::invalid_argument("path: KImultiplier must be finite, found " + number(spec.ki_multiplier));
  if (spec.tol) require_positive(*spec.tol, "tol");
  if (spec.angle_tol) require_positive(*spec.angle_tol, "angleTol");
  if (spec.v_tol) require_positive(*spec.v_tol, "vTol");
  if (spec.link_path && spec.frame != PathFrame::relative)
    throw std::invalid_argument("path: computeLinkPath needs a relativePath");
  for (std::size_t i = 0; i < spec.points.size(); ++i) {
    const ViaPoint& p = spec.points[i];
    const std::string at = "via point " + std::to_string(i);
    if (!p.position.allFinite()) throw std::invalid_argument("path: " + at + ": position must be finite");
    const double qn = p.orientation.coeffs().norm();
    if (!(qn > 0) || !std::isfinite(qn))
      throw std::invalid_argument("path: " + at + ": orientation must be a finite non-zero quaternion");
    auto check = [&](const std::optional<double>& own, const std::optional<double>& path, const char* name) {
      if (own) {
        require_positive(*own, at + ": " + name);
      } else if (!path) {
        throw std::invalid_argument("path: " + at + " has no " + name + " and the path sets none");
      }
    };
    check(p.tol, spec.tol, "tol");
    check(p.angle_tol, spec.angle_tol, "angleTol");
    check(p.v_tol, spec.v_tol, "vTol");
  }
}

PathGains path_gains(const PathSpec& spec) {
  require_positive(spec.vel, "vel");
  require_positive(spec.omega, "omega");
  require_positive(spec.max_acc, "maxAcc");
  require_positive(spec.max_omega_dot, "maxOmegaDot");
  PathGains g;
  // the line kp * d meets the braking curve sqrt(2 a d) where the latter reaches vel
  g.pd_thresh = spec.vel * spec.vel / (2 * spec.max_acc);
  g.kp = spec.vel / g.pd_thresh;
  g.ki = spec.ki_multiplier > 0 ? spec.ki_multiplier * g.kp : 0;
  g.qp_thresh = spec.omega * spec.omega / (2 * spec.max_omega_dot);
  g.qkp = spec.omega / g.qp_thresh;
  return g;
}

double braking_speed(double distance, double max_acc, double dt) {
  if (!(distance > 0)) return 0;
  // with speed (m + f) a dt, m whole and 0 <= f < 1, the steps until rest cover
  // a dt^2 (m + 1)(f + m / 2); invert that for the given distance
  const double delta = distance / (max_acc * dt * dt);
  // within the last step (m = 0 for sure, f = delta): the formula below without its sqrt
  if (delta < 0.5) return delta * max_acc * dt;
  // past ~1e24 steps' worth the lattice is finer than doubles: the continuous curve
  if (!(delta < 1e24)) return std::sqrt(2 * max_acc * distance);
  const double m = std::floor((std::sqrt(1 + 8 * delta) - 1) / 2);
  const double f = std::clamp(delta / (m + 1) - m / 2, 0.0, 1.0);
  return (m + f) * max_acc * dt;
}

double braking_cap_distance(double cap, double max_acc, double dt) {
  // braking_distance grows with speed and is never below cap^2 / (2 a), so at twice the
  // distance needed to stop from cap (plus a step at cap) braking_speed is about sqrt(2) cap,
  // on the lattice and on the continuous curve alike; cap^2 / a stands in when dt^2 underflows
  return std::max(2 * braking_distance(cap, max_acc, dt), cap * cap / max_acc) + 2 * cap * dt;
}

PathFollower::PathFollower(PathSpec spec) : spec_(std::move(spec)) {
  validate(spec_);
  gains_ = path_gains(spec_);
  // validate() made sure one of the two is there
  auto own_or_path = [](const std::optional<double>& own, const std::optional<double>& path) {
    return own ? *own : *path;
  };
  for (const ViaPoint& v : spec_.points) {
    points_.push_back({v.stop, v.position, v.orientation.normalized(), own_or_path(v.tol, spec_.tol),
                       own_or_path(v.angle_tol, spec_.angle_tol), own_or_path(v.v_tol, spec_.v_tol)});
  }

  const int n = static_cast<int>(points_.size());
  double total_len = 0;
  for (int i = 0; i + 1 < n; ++i) total_len += (points_[i + 1].position - points_[i].position).norm();
  by_angle_ = total_len == 0;

  // path measure from points[0]; braking distances to the next stop point
  done_measure_.assign(n, 0);
  for (int i = 0; i + 1 < n; ++i) {
    const double m = by_angle_ ? angle_between(points_[i].orientation, points_[i + 1].orientation)
                               : (points_[i + 1].position - points_[i].position).norm();
    done_measure_[i + 1] = done_measure_[i] + m;
  }
  total_measure_ = done_measure_[n - 1];
  rest_len_.assign(n, 0);
  rest_angle_.assign(n, 0);
  for (int i = n - 2; i >= 0; --i) {
    if (points_[i].stop) continue;
    rest_len_[i] = (points_[i + 1].position - points_[i].position).norm() + rest_len_[i + 1];
    rest_angle_[i] = angle_between(points_[i].orientation, points_[i + 1].orientation) + rest_angle_[i + 1];
  }
  reset();
}

void PathFollower::reset() {
  started_ = false;
  start_p_.setZero();
  start_q_.setIdentity();
  current_ = -1;
  target_ = 0;
  progress_ = 0;
  ep_.setZero();
  last_ = Twist{};
}

void PathFollower::require_frame(bool given) const {
  const bool relative = spec_.frame == PathFrame::relative;
  if (relative && !given) throw std::invalid_argument("path: a relative path needs the pose of its frame");
  if (!relative && given) throw std::invalid_argument("path: a world path takes no frame");
}

PathFollower::Segment PathFollower::segment() const {
  const int n = static_cast<int>(points_.size());
  if (done()) {
    const Point& last = points_[n - 1];
    return {last.position, last.position, last.orientation, last.orientation};
  }
  const Point& b = points_[target_];
  if (current_ >= 0) {
    const Point& a = points_[current_];
    return {a.position, b.position, a.orientation, b.orientation};
  }
  // before points[0] is reached the segment runs from where the TCP started
  if (started_) return {start_p_, b.position, start_q_, b.orientation};
  return {b.position, b.position, b.orientation, b.orientation};
}

namespace {

void check_finite_motion(const Pose& tcp, const Twist& tcp_velocity, const std::optional<FrameMotion>& frame) {
  if (!tcp.matrix().allFinite() || !tcp_velocity.linear.allFinite() || !tcp_velocity.angular.allFinite())
    throw std::invalid_argument("path: the TCP pose and velocity must be finite");
  if (frame && (!frame->pose.matrix().allFinite() || !frame->twist.linear.allFinite() ||
                !frame->twist.angular.allFinite()))
    throw std::invalid_argument("path: the frame pose and velocity must be finite");
}

}  // namespace

Twist PathFollower::compute_velocity(const Pose& tcp, const Twist& tcp_velocity, double dt,
                                     const std::optional<FrameMotion>& frame) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw std::invalid_argument("path: dt must be positive and finite, found " + number(dt));
  require_frame(frame.has_value());
  check_finite_motion(tcp, tcp_velocity, frame);

  // the TCP in path coordinates (a world path is a relative path in a frame at rest; it skips
  // the frame's identity products, which change no digit)
  const bool moving = frame.has_value();
  static const FrameMotion at_rest;  // (a reference: no copy of the frame per call)
  const FrameMotion& f = moving ? *frame : at_rest;
  const Eigen::Matrix3d R = f.pose.linear();
  auto into_path = [&](const Eigen::Vector3d& v) { return moving ? Eigen::Vector3d(R.transpose() * v) : v; };
  auto into_world = [&](const Eigen::Vector3d& v) { return moving ? Eigen::Vector3d(R * v) : v; };
  const Eigen::Vector3d r = tcp.translation() - f.pose.translation();
  const Eigen::Vector3d frame_v = f.twist.linear + f.twist.angular.cross(r);  // frame velocity at the TCP
  const Eigen::Vector3d p = into_path(r);
  // (a rotation matrix gives a unit quaternion to rounding: no normalisation)
  const Eigen::Quaterniond q =
      moving ? Eigen::Quaterniond(R.transpose() * tcp.linear()) : Eigen::Quaterniond(tcp.linear());
  const double speed = into_path(tcp_velocity.linear - frame_v).norm();
  if (!started_) {
    started_ = true;
    start_p_ = p;
    start_q_ = q;
  }

  const Remainder rest = advance(p, q, speed);
  // once done the command is zero (hold); the TCP was slower than vTol
  Twist cmd;
  Eigen::Vector3d link_v = Eigen::Vector3d::Zero();  // link_path: com velocity seen from the TCP, frame coordinates
  if (!done()) {
    project(p, q);
    cmd = command(rest, dt);
    if (spec_.link_path) link_v = link_velocity(p, q, rest, cmd, f.com);
  }
  last_ = cmd;

  // world command: the frame's own motion at the TCP plus the rotated relative command
  Twist out;
  out.angular = f.twist.angular + into_world(cmd.angular);
  if (spec_.link_path) {
    // the TCP velocity that gives the com that velocity relative to the TCP's frame:
    // c' - p' - w_tcp x (c - p) = link_v, with the frame at its measured motion
    const Eigen::Vector3d c_w = f.pose * f.com;
    out.linear = frame_v - (R * cmd.angular).cross(c_w - tcp.translation()) - R * link_v;
  } else {
    out.linear = frame_v + into_world(cmd.linear);
  }
  return out;
}

bool PathFollower::is_stop(int i) const { return points_[i].stop || i == static_cast<int>(points_.size()) - 1; }

// past every via point reached (the last one always counts as a stop point)
PathFollower::Remainder PathFollower::advance(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, double speed) {
  Remainder r;
  while (!done()) {
    const Point& t = points_[target_];
    r.e = t.position - p;
    r.d = r.e.norm();
    r.rot = rotation_vector(q, t.orientation);
    r.th = r.rot.norm();
    if (r.d >= t.tol || r.th >= t.angle_tol) break;
    if (is_stop(target_) && speed >= t.v_tol) break;
    current_ = target_++;
    progress_ = 0;
    ep_.setZero();
  }
  return r;
}

// the furthest projection onto the current segment
void PathFollower::project(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  const Segment s = segment();
  const Eigen::Vector3d ab = s.b - s.a;
  double lambda = 1;
  if (ab.squaredNorm() > 0) {
    lambda = (p - s.a).dot(ab) / ab.squaredNorm();
  } else if (const double turn = angle_between(s.qa, s.qb); turn > 0) {
    lambda = 1 - angle_between(q, s.qb) / turn;
  }
  progress_ = std::max(progress_, std::clamp(lambda, 0.0, 1.0));
}

// speed limits straight towards the target: cruise, brake for the next stop point, and cross
// a pass-through point slowly enough to land inside its tolerances; near a stop point the
// proportional laws kp d and qkp theta
PathFollower::SpeedLimits PathFollower::speed_limits(const Remainder& r, double dt) {
  const Point& t = points_[target_];
  const bool stop = is_stop(target_);
  if (dt != braking_dt_) {
    braking_dt_ = dt;
    lin_far_ = braking_cap_distance(spec_.vel, spec_.max_acc, dt);
    ang_far_ = braking_cap_distance(spec_.omega, spec_.max_omega_dot, dt);
  }
  SpeedLimits l;
  l.lin_cap = braking_limit(r.d + rest_len_[target_], spec_.vel, lin_far_, spec_.max_acc, dt);
  l.ang_cap = braking_limit(r.th + rest_angle_[target_], spec_.omega, ang_far_, spec_.max_omega_dot, dt);
  // crossing_speed(x, ...) >= braking_speed(x, ...), so beyond far it leaves the cap alone
  if (!stop && !(r.d > lin_far_)) l.lin_cap = std::min(l.lin_cap, crossing_speed(r.d, t.tol, spec_.max_acc, dt));
  if (!stop && !(r.th > ang_far_))
    l.ang_cap = std::min(l.ang_cap, crossing_speed(r.th, t.angle_tol, spec_.max_omega_dot, dt));
  l.lin = stop ? std::min(l.lin_cap, gains_.kp * r.d) : l.lin_cap;
  l.ang = stop ? std::min(l.ang_cap, gains_.qkp * r.th) : l.ang_cap;
  return l;
}

// the command in path coordinates towards the target
Twist PathFollower::command(const Remainder& r, double dt) {
  const SpeedLimits l = speed_limits(r, dt);
  const bool stop = is_stop(target_);
  // (reciprocals: each remainder divides several times; 0 when there is none)
  const double inv_d = r.d > 0 ? 1 / r.d : 0;      // 1/m
  const double inv_th = r.th > 0 ? 1 / r.th : 0;   // 1/rad
  const Eigen::Vector3d u = r.e * inv_d;
  const Eigen::Vector3d axis = r.rot * inv_th;
  // commands at the given speeds: integral term near a stop point, never faster than the
  // TCP can stop from, then the acceleration and speed bounds
  auto linear_command = [&](double speed) {
    Eigen::Vector3d v = u * speed;
    if (stop && r.d < gains_.pd_thresh && gains_.ki > 0) {
      ep_ += r.e * dt;
      v += gains_.ki * ep_;
    }
    v = saturate(v, l.lin_cap);
    return saturate(step_towards(last_.linear, v, spec_.max_acc * dt), spec_.vel);
  };
  auto angular_command = [&](double speed) {
    return saturate(step_towards(last_.angular, axis * speed, spec_.max_omega_dot * dt), spec_.omega);
  };

  // the motion that needs longer at its limits leads with its own law; the other covers the
  // same fraction of its remainder per step (within its limits), so the orientation stays
  // on the slerp between the via points
  const double t_lin = r.d > 0 && l.lin_cap > 0 ? r.d / l.lin_cap : 0;   // s, at the limits
  const double t_ang = r.th > 0 && l.ang_cap > 0 ? r.th / l.ang_cap : 0;
  // (a tie within rounding goes to the linear law: both finishing within this step is a
  // common tie, and rounding must not pick the law, or a change in the last digit of the
  // Jacobian changes the trajectory)
  Twist cmd;
  if (t_ang > t_lin * (1 + 1e-9)) {
    cmd.angular = angular_command(l.ang);
    const double rate = std::max(0.0, cmd.angular.dot(axis)) * inv_th;  // 1/s
    cmd.linear = linear_command(std::min(l.lin_cap, rate * r.d));
  } else {
    cmd.linear = linear_command(l.lin);
    const double rate = std::max(0.0, cmd.linear.dot(u)) * inv_d;  // 1/s
    cmd.angular = angular_command(std::min(l.ang_cap, rate * r.th));
  }
  return cmd;
}

// link paths: the com c seen from the TCP (its vector from the TCP, the TCP's orientation
// held): now q q^-1 (c - p) = c - p, at the target q q_t^-1 (c - p_t). It covers the same
// fraction of that line per step as the command covers of the TCP's remainder.
Eigen::Vector3d PathFollower::link_velocity(const Eigen::Vector3d& p, const Eigen::Quaterniond& q, const Remainder& r,
                                            const Twist& cmd, const Eigen::Vector3d& c) const {
  const Point& t = points_[target_];
  const double inv_d = r.d > 0 ? 1 / r.d : 0;
  const double inv_th = r.th > 0 ? 1 / r.th : 0;
  const Eigen::Vector3d goal = (q * t.orientation.conjugate()) * (c - t.position);
  const double frac = r.d > 0 ? std::max(0.0, cmd.linear.dot(r.e * inv_d)) * inv_d
                              : std::max(0.0, cmd.angular.dot(r.rot * inv_th)) * inv_th;  // 1/s
  return frac * (goal - (c - p));
}

double PathFollower::completion() const {
  if (done()) return 1;
  if (current_ < 0 || total_measure_ == 0) return 0;
  const double seg = done_measure_[target_] - done_measure_[current_];
  return std::clamp((done_measure_[current_] + progress_ * seg) / total_measure_, 0.0, 1.0);
}

Eigen::Vector3d PathFollower::cross_track_error(const Eigen::Vector3d& pos,
                                                const std::optional<Pose>& frame) const {
  require_frame(frame.has_value());
  // (a world path skips the frame's identity transforms, which change no digit)
  const Eigen::Vector3d p = frame ? Eigen::Vector3d(frame->inverse(Eigen::Isometry) * pos) : pos;
  const Segment s = segment();
  const Eigen::Vector3d ab = s.b - s.a;
  const double lambda = ab.squaredNorm() > 0 ? std::clamp((p - s.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0;
  const Eigen::Vector3d error = s.a + lambda * ab - p;
  return frame ? Eigen::Vector3d(frame->linear() * error) : error;
}

Eigen::Vector3d PathFollower::orientation_error(const Eigen::Quaterniond& q,
                                                const std::optional<Pose>& frame) const {
  require_frame(frame.has_value());
  const Segment s = segment();
  const Eigen::Quaterniond target = s.qa.slerp(progress_, s.qb);
  if (!frame) return rotation_vector(q.normalized(), target);
  const Eigen::Matrix3d R = frame->linear();
  const Eigen::Quaterniond q_rel = Eigen::Quaterniond(R.transpose() * q.normalized().toRotationMatrix());
  return R * rotation_vector(q_rel, target);
}

}  // namespace d2k
