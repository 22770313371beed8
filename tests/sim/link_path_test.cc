// computeLinkPath: a relativePath whose frame link's centre of mass moves on a straight line
// as seen from the TCP, checked by integrating the commands of PathFollower exactly as a
// perfectly tracking robot would, and end to end through evaluate().
#include <gtest/gtest.h>

#include <cmath>

#include "eval_fixture.h"

namespace d2k {
namespace {

constexpr double kPi = 3.14159265358979323846;

// distance of x from the line through a and b
double off_line(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d u = (b - a).normalized();
  return ((x - a) - (x - a).dot(u) * u).norm();
}

PathSpec quarter_turn(bool link_path) {
  PathSpec s;
  s.frame = PathFrame::relative;
  s.link_path = link_path;
  s.vel = 0.2;
  s.omega = 1;
  s.max_acc = 1;
  s.max_omega_dot = 2;
  s.tol = 1e-3;
  s.angle_tol = 1e-3;
  s.v_tol = 0.01;
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  s.points = {test::via(true, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()),
              test::via(true, Eigen::Vector3d(0, 0.2, 0), turned)};
  return s;
}

// the TCP moved by its own commands in a frame at rest with its com at (0.3, 0, 0): the largest
// distance of the com, in TCP coordinates, from the straight line between where it starts,
// (0.3, 0, 0), and where it ends, Rz(-90) ((0.3, 0, 0) - (0, 0.2, 0)) = (-0.2, -0.3, 0)
double com_off_line(bool link_path, Pose* end) {
  PathFollower f(quarter_turn(link_path));
  FrameMotion frame;
  frame.com = Eigen::Vector3d(0.3, 0, 0);
  Pose tcp = Pose::Identity();
  Twist tw;
  const double dt = 1e-3;
  const Eigen::Vector3d a(0.3, 0, 0), b(-0.2, -0.3, 0);
  double worst = 0;
  for (int step = 0; step < 20000 && !f.done(); ++step) {
    tw = f.compute_velocity(tcp, tw, dt, frame);
    tcp.translation() += tw.linear * dt;
    const double w = tw.angular.norm();
    if (w > 0) tcp.linear() = Eigen::AngleAxisd(w * dt, tw.angular / w).toRotationMatrix() * tcp.linear();
    worst = std::max(worst, off_line(tcp.linear().transpose() * (frame.com - tcp.translation()), a, b));
  }
  EXPECT_TRUE(f.done());
  *end = tcp;
  return worst;
}

TEST(LinkPath, ComMovesStraightAsSeenFromTheTcp) {
  Pose end;
  EXPECT_LT(com_off_line(true, &end), 1e-3);
  // the via point is still the TCP's pose in the frame
  EXPECT_LT((end.translation() - Eigen::Vector3d(0, 0.2, 0)).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(end.linear().transpose() * Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix()).angle(), 1e-3);
}

TEST(LinkPath, WithoutItTheComSwingsOffTheLine) {
  // halfway the TCP is at (0, 0.1, 0) turned 45 degrees: the com is 0.16 m off the line
  Pose end;
  EXPECT_GT(com_off_line(false, &end), 0.1);
  EXPECT_LT((end.translation() - Eigen::Vector3d(0, 0.2, 0)).norm(), 1e-3);
}

TEST(LinkPath, OnlyARelativePathTakesIt) {
  PathSpec s = quarter_turn(true);
  s.frame = PathFrame::world;
  try {
    validate(s);
    FAIL() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "path: computeLinkPath needs a relativePath");
  }
}

TEST(LinkPath, ReadFromTheRelativePathSection) {
  const Task t = read_task(test::kSource + "/tests/data/link_path/eval.p");
  ASSERT_EQ(t.paths.size(), 1u);
  EXPECT_TRUE(t.paths[0].spec.link_path);
  EXPECT_EQ(t.paths[0].spec.frame, PathFrame::relative);
  EXPECT_EQ(t.paths[0].relative_to, "box");
}

// end to end: the arm turns its tool a quarter turn about the vertical while moving 0.2 m in the
// frame of a box resting in the world; seen from the tool, the box's centre moves straight
double box_off_line(bool link_path) {
  Task task = read_task(test::kSource + "/tests/data/link_path/eval.p");
  task.paths[0].spec.link_path = link_path;
  const Design d = test::prepare(task, test::bundled_robot("arm_path"));
  EXPECT_TRUE(d.model) << d.error;
  if (!d.model) return NAN;
  Trace tr;
  const Evaluation e = test::run(d, &tr);
  EXPECT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed) << e.reason;
  const Pose box = task.payloads[0].origin;
  const Eigen::Vector3d com = box * task.payloads[0].mass.com;
  auto col = [&](const std::string& n) {
    size_t c = 0;
    while (c < tr.columns.size() && tr.columns[c] != n) ++c;
    return c;
  };
  const size_t x = col("tcp0.x"), qw = col("tcp0.qw");
  EXPECT_LT(qw, tr.columns.size());
  // the com in tool coordinates, from where the path starts (the first via point reached) to its end
  std::vector<Eigen::Vector3d> seen;
  for (const auto& row : tr.rows) {
    const Eigen::Quaterniond q(row[qw], row[qw + 1], row[qw + 2], row[qw + 3]);
    seen.push_back(q.conjugate() * (com - Eigen::Vector3d(row[x], row[x + 1], row[x + 2])));
  }
  const PathSpec& s = task.paths[0].spec;
  const Pose tcp0 = box * Pose(Eigen::Translation3d(s.points[0].position) * s.points[0].orientation);
  const Pose tcp1 = box * Pose(Eigen::Translation3d(s.points[1].position) * s.points[1].orientation);
  const Eigen::Vector3d a = tcp0.inverse() * com, b = tcp1.inverse() * com;
  double worst = 0;
  bool started = false;
  for (const auto& v : seen) {
    started = started || (v - a).norm() < 0.01;
    if (started) worst = std::max(worst, off_line(v, a, b));
  }
  EXPECT_TRUE(started);
  EXPECT_LT((seen.back() - b).norm(), 0.01);
  return worst;
}

TEST(LinkPath, EvaluatedArmMovesTheBoxCentreStraightInItsToolFrame) {
  const double with = box_off_line(true), without = box_off_line(false);
  // within the start's angleTol (0.05 rad) times the 0.3 m from tool to centre; without it
  // the centre is 0.07 m off the line halfway (tool 0.1 m along, turned 45 degrees)
  EXPECT_LT(with, 0.015);
  EXPECT_GT(without, 0.05);
}

}  // namespace
}  // namespace d2k
