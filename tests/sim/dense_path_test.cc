// A path of many via points is drawn with at most kMaxPathMarkers of them: 300,000 points once
// made 60 MB of MJCF per design, every design a failed compile.
#include <gtest/gtest.h>

#include "d2k/sim/design.h"
#include "sim/eval_fixture.h"

namespace d2k {
namespace {

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t i = text.find(part); i != std::string::npos; i = text.find(part, i + 1)) ++n;
  return n;
}

TEST(DensePath, AtMostAThousandMarkersAndTheDesignStillCompiles) {
  Task task = test::bundled_task("arm_path");
  const ViaPoint first = task.paths.at(0).spec.points.front();
  std::vector<ViaPoint>& points = task.paths.at(0).spec.points;
  points.assign(5000, first);
  for (size_t i = 0; i < points.size(); ++i) points[i].position.x() += 1e-5 * static_cast<double>(i);
  const Design d = test::prepare(task, test::bundled_robot("arm_path"));
  ASSERT_TRUE(d.model) << d.error;
  EXPECT_EQ(count(export_mjcf(d), "name=\"via_route_"), kMaxPathMarkers);  // every fifth of 5000
  EXPECT_EQ(count(export_mjcf(d), "name=\"via_route_5\""), 1u);
  EXPECT_EQ(count(export_mjcf(d), "name=\"via_route_4\""), 0u);
  // a path of its original five points draws all five
  const Design five = test::prepare(test::bundled_task("arm_path"), test::bundled_robot("arm_path"));
  EXPECT_EQ(count(export_mjcf(five), "name=\"via_route_"), 5u);
}

}  // namespace
}  // namespace d2k
