// findBasePoses (tutorial pathEvaluator): with baseFixed = 0 a mobile base first finds, for
// each path group, a pose from which its tool starts the group's paths; with baseFixed = 1 it
// stays where the task put it. The robots are simpleRoverBase designs in tests/data/base_search.
#include <gtest/gtest.h>

#include <cmath>

#include "eval_fixture.h"

namespace d2k {
namespace {

const std::string kDir = test::kSource + "/tests/data/base_search/";
constexpr double kPi = 3.14159265358979323846;

Task base_task(bool fixed) {
  Task t = read_task(kDir + "eval.p");
  t.base_fixed = fixed;
  return t;
}

// the trace column of the joint position whose name ends in suffix
size_t column(const Trace& tr, const std::string& suffix) {
  for (size_t c = 0; c < tr.columns.size(); ++c) {
    const std::string& n = tr.columns[c];
    if (n.rfind("q:", 0) == 0 && n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      return c;
  }
  ADD_FAILURE() << "no column " << suffix;
  return 0;
}

// the rover's planar pose in one trace row
struct BasePose {
  double x, y, heading;  // m, m, rad
};

BasePose base_at(const Trace& tr, size_t row) {
  return {tr.rows.at(row)[column(tr, "simpleRoverBase_x")], tr.rows.at(row)[column(tr, "simpleRoverBase_y")],
          tr.rows.at(row)[column(tr, "simpleRoverBase_heading")]};
}

// the task's path tolerances: the tool is on a via point within these
constexpr double kTol = 0.005, kAngleTol = 0.05;  // m, rad

TEST(BaseSearch, MastTcpIsTheChassisPoseRaisedByTheMast) {
  // the hand computation the path files rest on: at the zero pose the tool sits 0.87 m above
  // the base origin (chassis top 0.27 m, mast 0.5 m, tool 0.1 m), pointing up
  const Design d = test::prepare(base_task(false), read_configuration(kDir + "mast.l"));
  ASSERT_TRUE(d.model) << d.error;
  const Pose tcp = test::zero_pose_tcp(d);
  EXPECT_NEAR(tcp.translation().x(), 0, 1e-9);
  EXPECT_NEAR(tcp.translation().y(), 0, 1e-9);
  EXPECT_NEAR(tcp.translation().z(), 0.87, 1e-9);
  EXPECT_TRUE(tcp.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-9)) << tcp.linear();
}

// group 0 runs east from (3, 0) heading 0, group 1 north from (3.5, 2) heading 90 degrees;
// the rigid robot can only start them with its base exactly there
TEST(BaseSearch, MastRoverFindsTheBasePoseOfEachGroup) {
  const Task task = base_task(false);
  ASSERT_EQ(task.num_groups(), 2);
  const Design d = test::prepare(task, read_configuration(kDir + "mast.l"));
  ASSERT_TRUE(d.model) << d.error;
  Trace tr;
  const Evaluation e = test::run(d, &tr);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed) << e.reason;
  EXPECT_EQ(test::metric(e, MetricId::PathCompletion), 1.0);
  ASSERT_GT(tr.rows.size(), 2u);

  const BasePose first = base_at(tr, 0);
  EXPECT_NEAR(first.x, 3.0, kTol);
  EXPECT_NEAR(first.y, 0.0, kTol);
  EXPECT_NEAR(first.heading, 0.0, kAngleTol);
  // group 1 starts where the base jumps (the search is not part of the evaluation)
  size_t start1 = 0;
  for (size_t r = 1; r < tr.rows.size() && !start1; ++r)
    if (std::abs(base_at(tr, r).y - base_at(tr, r - 1).y) > 0.5) start1 = r;
  ASSERT_GT(start1, 0u);
  const BasePose before = base_at(tr, start1 - 1), second = base_at(tr, start1);
  EXPECT_NEAR(before.x, 3.5, kTol);  // the end of group 0
  EXPECT_NEAR(before.y, 0.0, kTol);
  EXPECT_NEAR(second.x, 3.5, kTol);
  EXPECT_NEAR(second.y, 2.0, kTol);
  EXPECT_NEAR(second.heading, kPi / 2, kAngleTol);
  const BasePose last = base_at(tr, tr.rows.size() - 1);
  EXPECT_NEAR(last.x, 3.5, kTol);
  EXPECT_NEAR(last.y, 2.5, kTol);

  // simulated time is the two 0.5 m segments only, each L/vel + vel/maxAcc (the trapezoid),
  // not the 3.6 m drives of the search
  const double segment = 0.5 / 0.4 + 0.4 / 1.5;
  EXPECT_NEAR(e.sim_time, 2 * segment, 0.1);
  EXPECT_EQ(e.steps, static_cast<long>(tr.rows.size()));
}

TEST(BaseSearch, FixedMastRoverStaysWhereTheTaskPutIt) {
  const Design d = test::prepare(base_task(true), read_configuration(kDir + "mast.l"));
  ASSERT_TRUE(d.model) << d.error;
  Trace tr;
  const Evaluation e = test::run(d, &tr);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_FALSE(e.completed);
  EXPECT_EQ(test::metric(e, MetricId::PathCompletion), 0.0);
  ASSERT_FALSE(tr.rows.empty());
  for (size_t r = 0; r < tr.rows.size(); ++r) {
    const BasePose b = base_at(tr, r);
    ASSERT_EQ(b.x, 0.0) << r;
    ASSERT_EQ(b.y, 0.0) << r;
    ASSERT_EQ(b.heading, 0.0) << r;
  }
}

// the arm_path arm on a rover, its route moved 3 m east and 1 m north (and up by the rover's
// height over the fixed base): out of reach from the start, reachable once the base has moved
Task far_route_task(bool fixed) {
  Task t = base_task(fixed);
  const Task arm = test::bundled_task("arm_path");
  t.paths.resize(1);
  t.paths[0].spec = arm.paths[0].spec;
  for (ViaPoint& v : t.paths[0].spec.points) v.position += Eigen::Vector3d(3, 1, 0.22);
  return t;
}

TEST(BaseSearch, RoverArmDrivesWithinReachOfARouteOutOfReach) {
  const Task task = far_route_task(false);
  const Design d = test::prepare(task, read_configuration(kDir + "rover_arm.l"));
  ASSERT_TRUE(d.model) << d.error;
  // reach: shoulder axis to tool with the arm straight (its zero pose)
  const mjModel* m = d.model->get();
  MjDataPtr zero = d.model->make_data();
  mj_kinematics(m, zero.get());
  const int shoulder = mj_name2id(m, mjOBJ_JOINT, "m2_offsetElbow_q");
  ASSERT_GE(shoulder, 0);
  const Eigen::Vector3d anchor0 = Eigen::Map<const Eigen::Vector3d>(zero->xanchor + 3 * shoulder);
  const double reach = (test::zero_pose_tcp(d).translation() - anchor0).norm();
  for (const ViaPoint& v : task.paths[0].spec.points) EXPECT_GT((v.position - anchor0).norm(), 2 * reach);

  Trace tr;
  const Evaluation e = test::run(d, &tr);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed) << e.reason;
  EXPECT_EQ(test::metric(e, MetricId::PathCompletion), 1.0);
  // the found pose: every via point within reach of the shoulder, which the base carried
  // there (the shoulder's anchor moves with x, y and heading only)
  const BasePose b = base_at(tr, 0);
  const Eigen::Vector3d anchor = Eigen::AngleAxisd(b.heading, Eigen::Vector3d::UnitZ()) * anchor0 +
                                 Eigen::Vector3d(b.x, b.y, 0);
  for (const ViaPoint& v : task.paths[0].spec.points) EXPECT_LT((v.position - anchor).norm(), reach);
}

TEST(BaseSearch, FixedRoverArmCannotReachTheRoute) {
  const Design d = test::prepare(far_route_task(true), read_configuration(kDir + "rover_arm.l"));
  ASSERT_TRUE(d.model) << d.error;
  Trace tr;
  const Evaluation e = test::run(d, &tr);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_FALSE(e.completed);
  EXPECT_EQ(test::metric(e, MetricId::PathCompletion), 0.0);
  for (size_t r = 0; r < tr.rows.size(); ++r) {
    const BasePose b = base_at(tr, r);
    ASSERT_EQ(b.x, 0.0) << r;
    ASSERT_EQ(b.y, 0.0) << r;
    ASSERT_EQ(b.heading, 0.0) << r;
  }
}

}  // namespace
}  // namespace d2k
