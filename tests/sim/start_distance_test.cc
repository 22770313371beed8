// startDistanceMetric: the smallest pose error of a tool to the start of its path (distance plus
// angle x tol / angleTol), checked against the recorded trajectory of the same run, and 0 for a
// robot that reaches it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "eval_fixture.h"

namespace d2k::test {
namespace {

size_t column(const Trace& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  EXPECT_NE(it, t.columns.end()) << name;
  return static_cast<size_t>(it - t.columns.begin());
}

TEST(StartDistanceMetric, IsTheClosestApproachOfTheToolToThePathStart) {
  const Task task = bundled_task("payload_lift");
  const Design d = prepare(task, read_configuration(kSource + "/tests/data/synth/short_reach_arm.l"));
  Trace trace;
  const Evaluation e = run(d, &trace);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_FALSE(e.completed);
  EXPECT_EQ(e.value(MetricId::PathCompletion, MetricMode::None), 0);
  // the same pose error from the recorded tool poses, by hand: distance + angle x tol / angleTol
  const PathSpec& spec = task.paths.at(0).spec;
  const Eigen::Vector3d start = spec.points.at(0).position;
  const Eigen::Quaterniond q0 = spec.points.at(0).orientation.normalized();
  const double per_rad = *spec.tol / *spec.angle_tol;
  EXPECT_DOUBLE_EQ(per_rad, 0.1);  // m/rad: 5 mm and 0.05 rad in eval.p
  const size_t x = column(trace, "tcp0.x"), y = column(trace, "tcp0.y"), z = column(trace, "tcp0.z");
  const size_t qw = column(trace, "tcp0.qw"), qx = column(trace, "tcp0.qx"), qy = column(trace, "tcp0.qy"),
               qz = column(trace, "tcp0.qz");
  double closest = INFINITY;
  for (const auto& row : trace.rows) {
    const Eigen::Quaterniond q(row[qw], row[qx], row[qy], row[qz]);
    const double angle = 2 * std::acos(std::min(1.0, std::abs(q.normalized().dot(q0))));
    closest = std::min(closest, (Eigen::Vector3d(row[x], row[y], row[z]) - start).norm() + per_rad * angle);
  }
  const double metric = e.value(MetricId::StartDistance, MetricMode::None);
  EXPECT_GT(metric, 0.3);  // m: far short of the start
  EXPECT_NEAR(metric, closest, 1e-4);
}

TEST(StartDistanceMetric, IsZeroOnceTheToolReachedTheStart) {
  for (const char* t : {"arm_path", "payload_lift"}) {
    const Evaluation e = run(prepare(bundled_task(t), bundled_robot(t)));
    ASSERT_TRUE(e.ok()) << t << ": " << e.reason;
    EXPECT_EQ(e.value(MetricId::StartDistance, MetricMode::None), 0) << t;
  }
}

}  // namespace
}  // namespace d2k::test
