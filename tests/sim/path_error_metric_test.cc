// pathErrorMetric and orientationErrorMetric sample the steps on a path only: the way to a
// path's start is not part of it, so MIN, AVG and RMS are over the steps after the start was
// reached (before, MIN was the 0 of those first steps, whatever the tracking).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "d2k/sim/evaluate.h"
#include "d2k/sim/trace.h"
#include "eval_fixture.h"

namespace d2k {
namespace {

using test::metric;

size_t column(const Trace& t, const std::string& name) {
  return static_cast<size_t>(std::find(t.columns.begin(), t.columns.end(), name) - t.columns.begin());
}

TEST(PathErrorMetric, StepsBeforeThePathStartsAreNoSamples) {
  // the arm_path robot starts at its path's first via point: move that point 5 cm away, so
  // that the arm first travels to it
  Task task = test::bundled_task("arm_path");
  ViaPoint& start = task.paths.at(0).spec.points.at(0);
  start.position.x() -= 0.05;
  const Design d = test::prepare(task, test::bundled_robot("arm_path"));
  ASSERT_TRUE(d.model) << d.error;
  Trace trace;
  const Evaluation e = test::run(d, &trace);
  ASSERT_TRUE(e.ok()) << e.reason;

  // a row is on the path once the follower aims past the first via point (the trace is
  // written with the same follower state the metrics are sampled with)
  const size_t tx = column(trace, "target0.x"), ty = column(trace, "target0.y"), tz = column(trace, "target0.z");
  const size_t err = column(trace, "err0.pos");
  ASSERT_LT(err, trace.columns.size());
  std::vector<double> on_path;
  int before = 0;
  for (const auto& row : trace.rows) {
    const bool at_first = row[tx] == start.position.x() && row[ty] == start.position.y() && row[tz] == start.position.z();
    if (at_first && on_path.empty()) {
      ++before;
      continue;
    }
    on_path.push_back(row[err]);
  }
  ASSERT_GT(before, 5) << "the arm should need steps to reach the start";
  ASSERT_GT(on_path.size(), 100u);
  const double lo = *std::min_element(on_path.begin(), on_path.end());
  const double hi = *std::max_element(on_path.begin(), on_path.end());
  double sum = 0;
  for (double v : on_path) sum += v;
  EXPECT_GT(lo, 0);
  EXPECT_DOUBLE_EQ(metric(e, MetricId::PathError, MetricMode::Min), lo);
  EXPECT_DOUBLE_EQ(metric(e, MetricId::PathError, MetricMode::Max), hi);
  EXPECT_NEAR(metric(e, MetricId::PathError, MetricMode::Avg), sum / static_cast<double>(on_path.size()), 1e-15);
  EXPECT_EQ(e.metrics[static_cast<int>(MetricId::PathError)].count, static_cast<long>(on_path.size()));
  EXPECT_EQ(e.metrics[static_cast<int>(MetricId::OrientationError)].count, static_cast<long>(on_path.size()));
}

}  // namespace
}  // namespace d2k
