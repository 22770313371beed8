// relativePath end to end through evaluate(): via points in the base link's frame and in a
// payload's frame reach the world poses the frame maps them to, computed here by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "eval_fixture.h"

namespace d2k {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 0.005, kAngleTol = 0.05;  // m, rad: arm_path's path tolerances

Pose heading(double yaw, const Eigen::Vector3d& at) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.translation() = at;
  return p;
}

// the angle between two orientations
double angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

// the trace's columns named `prefix` + .x .y .z in one row
Eigen::Vector3d traced(const Trace& tr, size_t row, const std::string& prefix) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) {
    const std::string name = prefix + "." + "xyz"[k];
    size_t c = 0;
    while (c < tr.columns.size() && tr.columns[c] != name) ++c;
    EXPECT_LT(c, tr.columns.size()) << name;
    v[k] = c < tr.columns.size() ? tr.rows.at(row)[c] : NAN;
  }
  return v;
}

Eigen::Quaterniond traced_q(const Trace& tr, size_t row) {
  double q[4];
  const char* const names[4] = {"tcp0.qw", "tcp0.qx", "tcp0.qy", "tcp0.qz"};
  for (int k = 0; k < 4; ++k) {
    size_t c = 0;
    while (c < tr.columns.size() && tr.columns[c] != names[k]) ++c;
    q[k] = c < tr.columns.size() ? tr.rows.at(row)[c] : NAN;
  }
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
}

// arm_path with its base placed at (1, 2, 0) turned 90 degrees, and its route given in the
// base link's frame: the route's last point (0.35, -0.25, 0.6), tool down (r i j k = 0 1 0 0),
// is at (1 + 0.25, 2 + 0.35, 0.6) in the world, tool down turned 90 degrees about z
TEST(RelativePathEval, ViaPointsInTheBaseFrameFollowTheBasePose) {
  Task task = test::bundled_task("arm_path");
  task.origin = heading(kPi / 2, Eigen::Vector3d(1, 2, 0));
  task.paths[0].spec.frame = PathFrame::relative;
  const Design d = test::prepare(task, test::bundled_robot("arm_path"));
  ASSERT_TRUE(d.model) << d.error;
  Trace tr;
  const Evaluation e = test::run(d, &tr);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed) << e.reason;
  ASSERT_FALSE(tr.rows.empty());
  const size_t last = tr.rows.size() - 1;
  const Eigen::Vector3d expected(1.25, 2.35, 0.6);
  EXPECT_NEAR((traced(tr, last, "target0") - expected).norm(), 0, 1e-12);
  EXPECT_LT((traced(tr, last, "tcp0") - expected).norm(), kTol);
  const Eigen::Matrix3d down_turned =
      Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()) * Eigen::Quaterniond(0, 1, 0, 0).toRotationMatrix();
  EXPECT_LT(angle(traced_q(tr, last).toRotationMatrix(), down_turned), kAngleTol);

  // the same route written in world coordinates by hand is the same motion
  Task world = task;
  world.paths[0].spec.frame = PathFrame::world;
  for (ViaPoint& v : world.paths[0].spec.points) {
    v.position = task.origin * v.position;
    v.orientation = Eigen::Quaterniond(task.origin.linear()) * v.orientation;
  }
  Trace wtr;
  const Evaluation w = test::run(test::prepare(world, test::bundled_robot("arm_path")), &wtr);
  ASSERT_TRUE(w.ok()) << w.reason;
  EXPECT_TRUE(w.completed);
  EXPECT_EQ(w.steps, e.steps);
  EXPECT_LT((traced(wtr, wtr.rows.size() - 1, "tcp0") - traced(tr, last, "tcp0")).norm(), 1e-6);
}

// a box resting in the world at (0.45, 0, 0.3) turned 90 degrees about z; the path runs in its
// frame from (0, 0, 0.3) to (0.2, 0, 0.3), tool along the box's -z (r i j k = 0 1 0 0): in the
// world from (0.45, 0, 0.6) to (0.45, 0.2, 0.6), tool down turned 90 degrees
TEST(RelativePathEval, ViaPointsInAPayloadFrameFollowThePayloadPose) {
  Task task = test::bundled_task("arm_path");
  TaskPayload box = test::bundled_task("payload_lift").payloads.at(0);
  box.origin = heading(kPi / 2, Eigen::Vector3d(0.45, 0, 0.3));
  task.payloads = {box};
  TaskPath& p = task.paths[0];
  p.spec.frame = PathFrame::relative;
  p.relative_to = box.label;
  const Eigen::Quaterniond down(0, 1, 0, 0);
  p.spec.points = {test::via(true, Eigen::Vector3d(0, 0, 0.3), down), test::via(true, Eigen::Vector3d(0.2, 0, 0.3), down)};
  const Design d = test::prepare(task, test::bundled_robot("arm_path"));
  ASSERT_TRUE(d.model) << d.error;
  ASSERT_GT(d.payload_body.at(0), 0);
  Trace tr;
  const Evaluation e = test::run(d, &tr);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed) << e.reason;
  const size_t last = tr.rows.size() - 1;
  const Eigen::Vector3d expected(0.45, 0.2, 0.6);
  EXPECT_NEAR((traced(tr, last, "target0") - expected).norm(), 0, 1e-12);
  EXPECT_LT((traced(tr, last, "tcp0") - expected).norm(), kTol);
  const Eigen::Matrix3d down_turned = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()) * down.toRotationMatrix();
  EXPECT_LT(angle(traced_q(tr, last).toRotationMatrix(), down_turned), kAngleTol);
  EXPECT_EQ(test::metric(e, MetricId::PathCompletion), 1.0);
}

}  // namespace
}  // namespace d2k
