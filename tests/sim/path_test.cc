#include "d2k/sim/path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>

namespace d2k {
namespace {

constexpr double kPi = 3.14159265358979323846;

ViaPoint via(bool stop, Eigen::Vector3d p, Eigen::Quaterniond q = Eigen::Quaterniond::Identity()) {
  ViaPoint v;
  v.stop = stop;
  v.position = p;
  v.orientation = q;
  v.tol = 0.001;
  v.angle_tol = 0.01;
  v.v_tol = 0.01;
  return v;
}

PathSpec spec_of(std::vector<ViaPoint> points) {
  PathSpec s;
  s.points = std::move(points);
  s.vel = 0.5;
  s.omega = 1.0;
  s.max_acc = 1.0;
  s.max_omega_dot = 2.0;
  return s;
}

Pose pose_at(const Eigen::Vector3d& p, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Pose x = Pose::Identity();
  x.linear() = q.toRotationMatrix();
  x.translation() = p;
  return x;
}

// the world twist rotated and moved as a rigid motion over dt
Pose integrate(const Pose& x, const Twist& v, double dt) {
  Pose y = x;
  y.translation() += v.linear * dt;
  const double a = v.angular.norm() * dt;
  if (a > 0) y.linear() = Eigen::AngleAxisd(a, v.angular.normalized()).toRotationMatrix() * x.linear();
  return y;
}

// one recorded step of a simulated point TCP that tracks every command perfectly
struct Step {
  double t = 0;        // s, time at the start of the step
  Pose tcp;            // TCP when the command was computed (world)
  Twist cmd;           // world command
  Twist rel;           // command relative to the path frame
  double completion = 0;
  int current = -1;    // current point after the call
};

// frame(t) gives the relative path's frame at time t (unused for world paths)
std::vector<Step> simulate(PathFollower& f, Pose tcp, double dt, int max_steps,
                           const std::function<FrameMotion(double)>& frame = nullptr) {
  std::vector<Step> steps;
  Twist measured;
  for (int k = 0; k < max_steps && !f.done(); ++k) {
    Step s;
    s.t = k * dt;
    s.tcp = tcp;
    s.cmd = frame ? f.compute_velocity(tcp, measured, dt, frame(s.t)) : f.compute_velocity(tcp, measured, dt);
    s.rel = f.last_command();
    s.completion = f.completion();
    s.current = f.current_point();
    steps.push_back(s);
    tcp = integrate(tcp, s.cmd, dt);
    measured = s.cmd;
  }
  return steps;
}

// a via point's tolerances, its own or the path's
double tol_of(const PathSpec& spec, std::size_t i) { return spec.points[i].tol ? *spec.points[i].tol : *spec.tol; }
double v_tol_of(const PathSpec& spec, std::size_t i) {
  return spec.points[i].v_tol ? *spec.points[i].v_tol : *spec.v_tol;
}

// speed and acceleration bounds on the commands relative to the path frame; completion never
// decreases; the last call (done) drops a command slower than vTol to zero
void expect_bounds(const PathSpec& spec, const std::vector<Step>& steps, double dt) {
  Twist prev;
  double completion = 0;
  const int last = static_cast<int>(spec.points.size()) - 1;
  for (const Step& s : steps) {
    if (s.current == last) {
      ASSERT_EQ(&s, &steps.back());
      EXPECT_EQ(s.rel.linear, Eigen::Vector3d::Zero());
      EXPECT_EQ(s.rel.angular, Eigen::Vector3d::Zero());
      EXPECT_LT(prev.linear.norm(), v_tol_of(spec, last));
      EXPECT_EQ(s.completion, 1.0);
      break;
    }
    ASSERT_LE(s.rel.linear.norm(), spec.vel + 1e-9) << "t = " << s.t;
    ASSERT_LE(s.rel.angular.norm(), spec.omega + 1e-9) << "t = " << s.t;
    ASSERT_LE((s.rel.linear - prev.linear).norm() / dt, spec.max_acc * (1 + 1e-9)) << "t = " << s.t;
    ASSERT_LE((s.rel.angular - prev.angular).norm() / dt, spec.max_omega_dot * (1 + 1e-9)) << "t = " << s.t;
    ASSERT_GE(s.completion, completion) << "t = " << s.t;
    prev = s.rel;
    completion = s.completion;
  }
}

// the TCP pose and speed at the steps where each via point became reached
struct Arrival {
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
  double speed;  // m/s, measured speed (the previous command)
};
std::vector<Arrival> arrivals(const std::vector<Step>& steps) {
  std::vector<Arrival> out;
  int current = -1;
  Twist prev;
  for (const Step& s : steps) {
    for (; current < s.current; ++current)
      out.push_back({s.tcp.translation(), Eigen::Quaterniond(s.tcp.linear()), prev.linear.norm()});
    prev = s.cmd;
  }
  return out;
}

void expect_message(const std::function<void()>& f, const std::string& message) {
  try {
    f();
    FAIL() << "expected: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), message);
  }
}

TEST(PathSpec, ValidateNamesTheOffendingField) {
  const PathSpec good = spec_of({via(true, {0, 0, 0}), via(true, {1, 0, 0})});
  EXPECT_NO_THROW(validate(good));

  PathSpec s = good;
  s.points.clear();
  expect_message([&] { validate(s); }, "path: expected at least one via point, found none");
  s = good;
  s.vel = 0;
  expect_message([&] { validate(s); }, "path: vel must be positive and finite, found 0");
  s = good;
  s.omega = -1;
  expect_message([&] { validate(s); }, "path: omega must be positive and finite, found -1");
  s = good;
  s.max_acc = INFINITY;
  expect_message([&] { validate(s); }, "path: maxAcc must be positive and finite, found inf");
  s = good;
  s.max_omega_dot = NAN;
  expect_message([&] { validate(s); }, "path: maxOmegaDot must be positive and finite, found nan");
  s = good;
  s.ki_multiplier = NAN;
  expect_message([&] { validate(s); }, "path: KImultiplier must be finite, found nan");
  s = good;
  s.points[1].position.y() = NAN;
  expect_message([&] { validate(s); }, "path: via point 1: position must be finite");
  s = good;
  s.points[0].orientation.coeffs().setZero();
  expect_message([&] { validate(s); }, "path: via point 0: orientation must be a finite non-zero quaternion");
  s = good;
  s.points[1].tol = 0;
  expect_message([&] { validate(s); }, "path: via point 1: tol must be positive and finite, found 0");
  s = good;
  s.points[1].angle_tol = -0.5;
  expect_message([&] { validate(s); }, "path: via point 1: angleTol must be positive and finite, found -0.5");
  s = good;
  s.points[0].v_tol = 0;
  expect_message([&] { validate(s); }, "path: via point 0: vTol must be positive and finite, found 0");
  // useSameTol: points without tolerances take the path's
  s = good;
  s.points[1].angle_tol.reset();
  expect_message([&] { validate(s); }, "path: via point 1 has no angleTol and the path sets none");
  s.angle_tol = 0.02;
  EXPECT_NO_THROW(validate(s));
  s.tol = -1;
  expect_message([&] { validate(s); }, "path: tol must be positive and finite, found -1");
  s = good;
  s.vel = 0;
  expect_message([&] { PathFollower f(s); }, "path: vel must be positive and finite, found 0");
}

TEST(PathFollower, CallsAreCheckedForFrameAndStep) {
  PathFollower world(spec_of({via(true, {0, 0, 0})}));
  expect_message([&] { world.compute_velocity(Pose::Identity(), {}, 0); },
                 "path: dt must be positive and finite, found 0");
  Pose bad = Pose::Identity();
  bad.translation().x() = NAN;
  expect_message([&] { world.compute_velocity(bad, {}, 0.01); }, "path: the TCP pose and velocity must be finite");
  Twist fast;
  fast.angular.z() = INFINITY;
  expect_message([&] { world.compute_velocity(Pose::Identity(), fast, 0.01); },
                 "path: the TCP pose and velocity must be finite");
  expect_message([&] { world.compute_velocity(Pose::Identity(), {}, 0.01, FrameMotion{}); },
                 "path: a world path takes no frame");
  expect_message([&] { world.cross_track_error({0, 0, 0}, Pose::Identity()); },
                 "path: a world path takes no frame");
  PathSpec rs = spec_of({via(true, {0, 0, 0})});
  rs.frame = PathFrame::relative;
  PathFollower rel(rs);
  expect_message([&] { rel.compute_velocity(Pose::Identity(), {}, 0.01); },
                 "path: a relative path needs the pose of its frame");
  expect_message([&] { rel.orientation_error(Eigen::Quaterniond::Identity()); },
                 "path: a relative path needs the pose of its frame");
  FrameMotion moving;
  moving.twist.linear.y() = NAN;
  expect_message([&] { rel.compute_velocity(Pose::Identity(), {}, 0.01, moving); },
                 "path: the frame pose and velocity must be finite");
}

TEST(PathFollower, RoundingDoesNotPickTheLeadingLaw) {
  // so close to a stop point that the linear and the angular motion could both finish within
  // the step: their times at the limits tie at dt, to rounding. The two proportional laws
  // differ (kp 4/s, qkp 8/s), so a law picked by rounding would double the command for some
  // of these poses; the linear law leads at every one.
  const double dt = 0.01;
  const Eigen::Quaterniond goal(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  ViaPoint stop = via(true, {0.2, 0.1, 0.3}, goal);
  stop.tol = stop.angle_tol = 1e-12;
  PathSpec spec = spec_of({stop});
  spec.max_omega_dot = 4.0;
  const PathGains gains = path_gains(spec);
  ASSERT_EQ(gains.kp, 4.0);
  ASSERT_EQ(gains.qkp, 8.0);
  for (int k = 1; k <= 200; ++k) {
    const Eigen::Vector3d offset = Eigen::Vector3d(1, -2, 0.5).normalized() * (1e-7 * k);
    const double turn = 2e-7 * k;
    PathFollower f(spec);
    const Twist cmd = f.compute_velocity(
        pose_at(stop.position - offset, goal * Eigen::Quaterniond(Eigen::AngleAxisd(-turn, Eigen::Vector3d::UnitX()))), {}, dt);
    EXPECT_NEAR(cmd.linear.norm() / offset.norm(), gains.kp, 1e-6) << "pose " << k;
    EXPECT_NEAR(cmd.angular.norm() / turn, gains.kp, 1e-6) << "pose " << k;
  }
}

TEST(PathGains, FollowFromTheBounds) {
  PathSpec s = spec_of({via(true, {0, 0, 0})});
  PathGains g = path_gains(s);
  EXPECT_DOUBLE_EQ(g.pd_thresh, 0.125);  // 0.5^2 / (2 * 1)
  EXPECT_DOUBLE_EQ(g.kp, 4.0);           // 2 * 1 / 0.5
  EXPECT_DOUBLE_EQ(g.kp * g.pd_thresh, s.vel);
  EXPECT_DOUBLE_EQ(g.qp_thresh, 0.25);   // 1^2 / (2 * 2)
  EXPECT_DOUBLE_EQ(g.qkp, 4.0);          // 2 * 2 / 1
  EXPECT_EQ(g.ki, 0.0);
  s.ki_multiplier = 0.5;
  EXPECT_DOUBLE_EQ(path_gains(s).ki, 2.0);
}

TEST(BrakingSpeed, StopsExactlyAfterTheDistance) {
  const double a = 2, dt = 0.1;
  EXPECT_EQ(braking_speed(0, a, dt), 0.0);
  EXPECT_EQ(braking_speed(-1, a, dt), 0.0);
  // one step: speed d / dt
  EXPECT_DOUBLE_EQ(braking_speed(0.01, a, dt), 0.1);
  // speed 3 a dt = 0.6 then 0.4, 0.2: steps of 0.06 + 0.04 + 0.02
  EXPECT_NEAR(braking_speed(0.12, a, dt), 0.6, 1e-12);
  // from any distance, lowering by a dt per step covers the distance exactly
  for (double d : {0.005, 0.3, 1.234, 7.0}) {
    double v = braking_speed(d, a, dt), covered = 0;
    for (; v > 0; v -= a * dt) covered += v * dt;
    EXPECT_NEAR(covered, d, 1e-12) << d;
  }
  // close to sqrt(2 a d) for long distances, and that for vanishing steps
  EXPECT_NEAR(braking_speed(100, a, 0.001), std::sqrt(2 * a * 100), 0.002);
  EXPECT_DOUBLE_EQ(braking_speed(100, a, 1e-200), std::sqrt(2 * a * 100));
}

// the follower skips braking_speed beyond braking_cap_distance: there the limits
// min(cap, braking_speed(x)) and min(cap, crossing speed = braking_speed(x + more)) must be
// exactly cap, for steps from far finer to far coarser than the braking takes
TEST(BrakingSpeed, BeyondTheCapDistanceTheCapHolds) {
  std::mt19937 rng(7);
  auto log_uniform = [&](double lo, double hi) {
    return std::exp(std::uniform_real_distribution<double>(std::log(lo), std::log(hi))(rng));
  };
  for (int i = 0; i < 20000; ++i) {
    const double cap = log_uniform(1e-3, 1e2), a = log_uniform(1e-2, 1e3);
    const double dt = i % 100 == 0 ? 1e-200 : log_uniform(1e-6, 10);
    const double far = braking_cap_distance(cap, a, dt);
    ASSERT_TRUE(far > 0 && std::isfinite(far)) << cap << " " << a << " " << dt;
    const double x = far * (i % 10 == 0 ? 1 : log_uniform(1, 1e6));
    const double more = i % 2 == 0 ? 0 : log_uniform(1e-9, 1e3) * far;
    ASSERT_EQ(std::min(cap, braking_speed(x, a, dt)), cap) << cap << " " << a << " " << dt << " " << x;
    ASSERT_EQ(std::min(cap, braking_speed(x + more, a, dt)), cap) << cap << " " << a << " " << dt << " " << x;
    // by a margin far above rounding
    ASSERT_GT(braking_speed(x, a, dt), 1.2 * cap) << cap << " " << a << " " << dt << " " << x;
  }
}

// follows a two-stop-point straight path from its start and checks the whole run
void follow_straight_two_point_path(const PathSpec& spec) {
  PathFollower f(spec);
  EXPECT_EQ(f.completion(), 0.0);
  EXPECT_FALSE(f.at_start());
  const double dt = 0.001;
  const Pose start = pose_at(spec.points[0].position, spec.points[0].orientation);
  const auto steps = simulate(f, start, dt, 20000);
  ASSERT_TRUE(f.done());
  EXPECT_EQ(f.completion(), 1.0);
  expect_bounds(spec, steps, dt);
  EXPECT_EQ(steps.front().current, 0);  // the TCP starts at points[0]
  const auto arr = arrivals(steps);
  ASSERT_EQ(arr.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT((arr[i].position - spec.points[i].position).norm(), tol_of(spec, i));
    EXPECT_LT(arr[i].speed, v_tol_of(spec, i));
  }
  // a straight segment: the TCP never leaves the line
  PathFollower g(spec);
  Pose tcp = start;
  Twist v;
  double worst = 0;
  while (!g.done()) {
    v = g.compute_velocity(tcp, v, dt);
    if (!g.done()) worst = std::max(worst, g.cross_track_error(tcp.translation()).norm());
    tcp = integrate(tcp, v, dt);
  }
  EXPECT_LT(worst, 1e-12);
  // the hold: zero command from now on
  const Twist hold = g.compute_velocity(tcp, v, dt);
  EXPECT_EQ(hold.linear, Eigen::Vector3d::Zero());
  EXPECT_EQ(hold.angular, Eigen::Vector3d::Zero());
}

TEST(PathFollower, FollowsTheTutorialPathFile) {
  // tutorial 5.2 path file (second point's x restored), read with useSameTol = 1: the
  // tolerances come from the p-file
  PathSpec spec = spec_of({});
  spec.points = read_path_file(std::string(D2K_SOURCE_DIR) + "/tests/data/path/tutorial_corrected.txt", true);
  spec.tol = 0.001;
  spec.angle_tol = 0.01;
  spec.v_tol = 0.01;
  ASSERT_EQ(spec.points.size(), 2u);
  follow_straight_two_point_path(spec);
}

TEST(PathFollower, FollowsADiagonalTwoPointPath) {
  follow_straight_two_point_path(spec_of({via(true, {0, -0.5, 1.5}), via(true, {1, 0.5, 1.5})}));
}

TEST(PathFollower, StraightSegmentTakesTheTrapezoidTime) {
  const double L = 1.0, dt = 0.001;
  PathSpec spec = spec_of({via(true, {0, 0, 0}), via(true, {L, 0, 0})});
  // tight tolerances: done when the TCP has come to rest at the point
  spec.points[1].tol = 1e-6;
  spec.points[1].v_tol = 1e-3;
  PathFollower f(spec);
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 10000);
  ASSERT_TRUE(f.done());
  const double t = steps.size() * dt;
  const double hand = L / spec.vel + spec.vel / spec.max_acc;  // 2.5 s
  EXPECT_NEAR(t, hand, 2 * dt) << t;
  // cruising at vel in the middle
  EXPECT_NEAR(steps[1250].cmd.linear.x(), spec.vel, 1e-12);
}

// five points: a pass-through in line, a stop corner, a pass-through corner, the end
PathSpec corner_path() {
  return spec_of({via(true, {0, 0, 0}), via(false, {0.6, 0, 0}), via(true, {1.2, 0, 0}), via(false, {1.2, 0.8, 0}),
                  via(true, {0.4, 0.8, 0.3})});
}

TEST(PathFollower, StopsAtStopPointsAndPassesThroughTheOthers) {
  const PathSpec spec = corner_path();
  PathFollower f(spec);
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 40000);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  const auto arr = arrivals(steps);
  ASSERT_EQ(arr.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_LT((arr[i].position - spec.points[i].position).norm(), *spec.points[i].tol) << i;
    if (spec.points[i].stop) {
      EXPECT_LT(arr[i].speed, *spec.points[i].v_tol) << i;
    }
  }
  // in line, the pass-through point is crossed at full speed; at the corner the TCP slows but
  // does not stop
  EXPECT_NEAR(arr[1].speed, spec.vel, 1e-9);
  EXPECT_GT(arr[3].speed, 0.2 * spec.vel);
  EXPECT_EQ(f.completion(), 1.0);
}

TEST(PathFollower, CoarseStepsStillLandOnPassThroughPoints) {
  // at dt = 0.01 a step at vel is 5 mm, more than twice tol: the TCP slows before each
  // pass-through point so that one step lands within tol of it
  const PathSpec spec = corner_path();
  PathFollower f(spec);
  const double dt = 0.01;
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 4000);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  const auto arr = arrivals(steps);
  ASSERT_EQ(arr.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i)
    EXPECT_LT((arr[i].position - spec.points[i].position).norm(), *spec.points[i].tol) << i;
  EXPECT_LT(arr[1].speed * dt, 2 * *spec.points[1].tol);
}

TEST(PathFollower, BrakesAcrossPassThroughPointsForTheNextStop) {
  // the stop point is 5 cm after a pass-through point: braking starts on the first segment
  const PathSpec spec = spec_of({via(true, {0, 0, 0}), via(false, {0, 0, 0.8}), via(true, {0, 0, 0.85})});
  PathFollower f(spec);
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 10000);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  const auto arr = arrivals(steps);
  ASSERT_EQ(arr.size(), 3u);
  // crossing at the braking speed for the remaining 5 cm, sqrt(2 * 1 * 0.05) ~ 0.316 m/s
  EXPECT_NEAR(arr[1].speed, std::sqrt(2 * spec.max_acc * 0.05), 0.005);
  EXPECT_LT(arr[2].speed, *spec.points[2].v_tol);
}

TEST(PathFollower, CompletionGrowsByArcLength) {
  const PathSpec spec = spec_of({via(true, {0, 0, 0}), via(true, {1, 0, 0}), via(true, {1, 3, 0})});
  PathFollower f(spec);
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 40000);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  // while on the first segment completion is x / 4; on the second (1 + y) / 4
  for (const Step& s : steps) {
    const Eigen::Vector3d p = s.tcp.translation();
    if (s.current == 0 && p.x() > 0) {
      EXPECT_NEAR(s.completion, p.x() / 4, 1e-12);
    }
    if (s.current == 1 && p.y() > 0) {
      EXPECT_NEAR(s.completion, (1 + p.y()) / 4, 1e-12);
    }
  }
  EXPECT_EQ(steps.front().completion, 0.0);
}

TEST(PathFollower, PureRotationCompletesByAngle) {
  // all via points at one place: completion measures rotation, 0.5 rad then 1.5 rad
  const auto about_x = [](double a) { return Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX())); };
  const PathSpec spec = spec_of({via(true, {0, 0, 0}), via(true, {0, 0, 0}, about_x(0.5)),
                                 via(true, {0, 0, 0}, about_x(-1.0))});
  PathFollower f(spec);
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 20000);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  for (const Step& s : steps) {
    EXPECT_LT(s.tcp.translation().norm(), 1e-15);
    const double angle = Eigen::AngleAxisd(s.tcp.linear()).angle();
    if (s.current == 0) {
      EXPECT_NEAR(s.completion, angle / 2, 1e-9);
    }
  }
}

TEST(PathFollower, PointsWithoutTolerancesUseThePaths) {
  // a path file read with useSameTol = 1 carries no tolerances
  PathSpec spec = spec_of({via(true, {0, 0, 0}), via(true, {0.1, 0, 0})});
  for (ViaPoint& p : spec.points) {
    p.tol.reset();
    p.angle_tol.reset();
    p.v_tol.reset();
  }
  spec.tol = 0.02;
  spec.angle_tol = 0.01;
  spec.v_tol = 0.5;
  PathFollower f(spec);
  f.compute_velocity(pose_at({0, 0, 0}), {}, 0.001);
  ASSERT_EQ(f.current_point(), 0);
  // 15 mm short and moving at 0.4 m/s: within the path's tol and vTol
  Twist moving;
  moving.linear.x() = 0.4;
  f.compute_velocity(pose_at({0.085, 0, 0}), moving, 0.001);
  EXPECT_TRUE(f.done());
}

TEST(PathFollower, CrossTrackErrorIsTheVectorToTheSegment) {
  PathFollower f(spec_of({via(true, {0, 0, 0}), via(true, {1, 0, 0}), via(true, {1, 1, 0})}));
  // before the first call the segment is points[0]
  EXPECT_EQ(f.cross_track_error({0.5, 0.1, 0}), Eigen::Vector3d(-0.5, -0.1, 0));
  f.compute_velocity(pose_at({0, 0, 0}), {}, 0.01);  // points[0] reached
  ASSERT_EQ(f.current_point(), 0);
  EXPECT_EQ(f.cross_track_error({0.5, 0.1, 0}), Eigen::Vector3d(0, -0.1, 0));
  EXPECT_DOUBLE_EQ(f.cross_track_error({0.25, 0, -0.1}).norm(), 0.1);
  // beyond the ends the closest point is the end
  EXPECT_EQ(f.cross_track_error({-0.3, 0.4, 0}), Eigen::Vector3d(0.3, -0.4, 0));
  EXPECT_EQ(f.cross_track_error({1.5, 0, 0}), Eigen::Vector3d(-0.5, 0, 0));
}

TEST(PathFollower, ApproachesTheStartFirst) {
  const PathSpec spec = spec_of({via(true, {0.2, 0, 0}), via(true, {0.5, 0, 0})});
  PathFollower f(spec);
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at({0, 0, 0}), dt, 20000);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  for (const Step& s : steps) {
    if (s.current < 0) {
      EXPECT_EQ(s.completion, 0.0);
      EXPECT_FALSE(s.tcp.translation().x() > 0.2 + *spec.points[0].tol);
    }
  }
  const auto arr = arrivals(steps);
  ASSERT_EQ(arr.size(), 2u);
  EXPECT_LT(arr[0].speed, *spec.points[0].v_tol);
}

// small rotations take atan's series instead of atan2: still the exact rotation vector to
// rounding (cross-checked against Eigen's angle-axis), on both sides of the switch
TEST(PathFollower, OrientationErrorOfSmallRotationsIsExactToRounding) {
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> exponent(-12, -1);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Quaterniond qt = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized();
    const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    const double angle = std::pow(10.0, exponent(rng));
    // q is qt turned back by angle, so the rotation from q to qt is angle about axis
    const Eigen::Quaterniond q = Eigen::AngleAxisd(-angle, axis) * qt;
    PathFollower f(spec_of({via(true, {0, 0, 0}, qt)}));
    // (the follower normalises both, a change of their last digits)
    const Eigen::AngleAxisd expected(qt.normalized() * q.normalized().conjugate());
    const Eigen::Vector3d error = f.orientation_error(q);
    // relative to the rotation the product actually holds (q's own rounding is absolute)
    EXPECT_NEAR((error - expected.angle() * expected.axis()).norm(), 0, 1e-15 * expected.angle()) << angle;
    EXPECT_NEAR(error.norm(), angle, 1e-15) << angle;
  }
}

TEST(PathFollower, SinglePointPathIsDoneWhereItStarts) {
  PathFollower f(spec_of({via(true, {1, 2, 3})}));
  const Twist v = f.compute_velocity(pose_at({1, 2, 3.0005}), {}, 0.01);
  EXPECT_TRUE(f.done());
  EXPECT_EQ(f.completion(), 1.0);
  EXPECT_EQ(v.linear, Eigen::Vector3d::Zero());
  f.reset();
  EXPECT_FALSE(f.done());
  EXPECT_EQ(f.current_point(), -1);
  EXPECT_EQ(f.completion(), 0.0);
}

TEST(PathFollower, TurnsNinetyDegreesAboutZ) {
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  const PathSpec spec = spec_of({via(true, {0, 0, 0}), via(true, {0.4, 0, 0}, turned)});
  PathFollower f(spec);
  const double dt = 0.001;
  Pose tcp = pose_at({0, 0, 0});
  Twist v;
  double worst = 0;
  std::vector<Step> steps;
  while (!f.done() && steps.size() < 20000) {
    Step s;
    s.tcp = tcp;
    v = f.compute_velocity(tcp, v, dt);
    s.cmd = v;
    s.rel = v;
    s.completion = f.completion();
    s.current = f.current_point();
    steps.push_back(s);
    // the orientation keeps to the slerp along the segment
    worst = std::max(worst, f.orientation_error(Eigen::Quaterniond(tcp.linear())).norm());
    tcp = integrate(tcp, v, dt);
  }
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  // rotation (pi/2 at omega 1) is slower than translation, so it sets the time, pi/2 / omega +
  // omega / maxOmegaDot, and translation keeps pace: the orientation stays on the slerp
  EXPECT_NEAR(steps.size() * dt, kPi / 2 / spec.omega + spec.omega / spec.max_omega_dot, 0.02);
  EXPECT_LT(worst, 1e-3) << worst;
  const Eigen::Quaterniond q(tcp.linear());
  EXPECT_LT(q.angularDistance(turned), *spec.points[1].angle_tol);
  EXPECT_LT(f.orientation_error(q).norm(), *spec.points[1].angle_tol);
  EXPECT_LT((tcp.translation() - spec.points[1].position).norm(), *spec.points[1].tol);
  // the error's axis is z, its sign towards the goal
  PathFollower g(spec);
  g.compute_velocity(pose_at({0, 0, 0}), {}, dt);
  const Eigen::Vector3d e = g.orientation_error(Eigen::Quaterniond(Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitZ())));
  EXPECT_NEAR(e.x(), 0, 1e-15);
  EXPECT_NEAR(e.y(), 0, 1e-15);
  EXPECT_NEAR(e.z(), 0.2, 1e-12);
}

TEST(PathFollower, RelativePathMovesWithItsFrame) {
  PathSpec spec = spec_of({via(true, {0, 0, 0}), via(false, {0.3, 0.2, 0}), via(true, {0.6, 0, 0.1})});
  spec.frame = PathFrame::relative;
  PathFollower f(spec);
  const Eigen::Vector3d u(0.2, -0.1, 0.05);  // m/s, the frame's constant velocity
  const Eigen::Vector3d o(1, 2, 0);
  auto frame = [&](double t) {
    FrameMotion m;
    m.pose = pose_at(o + u * t);
    m.twist.linear = u;
    return m;
  };
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at(o), dt, 20000, frame);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  // every via point reached where it was in the frame at that moment
  int current = -1;
  for (const Step& s : steps) {
    for (; current < s.current; ++current) {
      const Eigen::Vector3d in_frame = s.tcp.translation() - (o + u * s.t);
      EXPECT_LT((in_frame - spec.points[current + 1].position).norm(), *spec.points[current + 1].tol);
    }
    // world command = frame velocity + relative command
    EXPECT_LT((s.cmd.linear - (u + s.rel.linear)).norm(), 1e-15);
  }
  // holding: the TCP moves with the frame
  const Twist hold = f.compute_velocity(steps.back().tcp, steps.back().cmd, dt, frame(steps.size() * dt));
  EXPECT_LT((hold.linear - u).norm(), 1e-15);
}

TEST(PathFollower, RelativePathInARotatingFrame) {
  PathSpec spec = spec_of({via(true, {0.5, 0, 0}), via(true, {0.5, 0.3, 0},
                                                       Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX())))});
  spec.frame = PathFrame::relative;
  PathFollower f(spec);
  const double w = 0.3;  // rad/s about world z
  auto frame = [&](double t) {
    FrameMotion m;
    m.pose = pose_at({0, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitZ())));
    m.twist.angular = {0, 0, w};
    return m;
  };
  const double dt = 0.001;
  const auto steps = simulate(f, pose_at({0.5, 0, 0}), dt, 20000, frame);
  ASSERT_TRUE(f.done());
  expect_bounds(spec, steps, dt);
  const Step& last = steps.back();
  const Pose rel = frame(last.t).pose.inverse() * last.tcp;
  EXPECT_LT((rel.translation() - spec.points[1].position).norm(), *spec.points[1].tol);
  EXPECT_LT(Eigen::Quaterniond(rel.linear()).angularDistance(spec.points[1].orientation), *spec.points[1].angle_tol);
}

TEST(PathFollower, IntegralGainRemovesADriftOffset) {
  // the TCP drifts at 3 mm/s against x: kp alone settles 0.75 mm short, outside tol
  PathSpec spec = spec_of({via(true, {0, 0, 0}), via(true, {0.2, 0, 0})});
  spec.points[1].tol = 0.0005;
  const Eigen::Vector3d drift(-0.003, 0, 0);
  auto run = [&](const PathSpec& s) {
    PathFollower f(s);
    Pose tcp = pose_at({0, 0, 0});
    Twist measured;
    for (int k = 0; k < 20000 && !f.done(); ++k) {
      Twist v = f.compute_velocity(tcp, measured, 0.001);
      v.linear += drift;
      tcp = integrate(tcp, v, 0.001);
      measured = v;
    }
    return f.done();
  };
  EXPECT_FALSE(run(spec));
  spec.ki_multiplier = 1.0;  // ki = 4 = kp^2 / 4: critically damped
  EXPECT_TRUE(run(spec));
}

}  // namespace
}  // namespace d2k
