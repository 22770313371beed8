// Designs that go wrong in simulation end as failed (or stopped) evaluations with a reason,
// never as a crash or an exception, and the same workspace serves the next design.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "eval_fixture.h"

namespace d2k {
namespace {

using test::metric;

bool starts_with(const std::string& s, const std::string& head) { return s.rfind(head, 0) == 0; }

// an arm folded back on itself: waist, shoulder, then a link bent through 180 degrees whose
// tool reaches down into the base plate (two joints away from it). With forearm 0.6 m the tool
// also goes through the floor.
std::string folded_arm(double forearm) {
  return R"((
 (fixedBase nil ((0 1 0 const inherit (const 0 0 1 0))))
 (inlineRevolute revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.05 0.05 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 2 0 const inherit (const 0 0 1 0))))
 (offsetElbow revoluteJointMat
   ((var 0 3 2 2) (var 0 3 2 1) (var 0 3 2 0)
    (const 0.04 0.04 1 0) (const 0.06 0.06 1 0) (const 0.003 0.003 1 0))
   ((1 3 0 const inherit (const 0 0 1 0))))
 (elbowLink2 materialList1
   ((var 0 3 2 0) (const 0.2 0.2 1 0) (const 0.1 0.1 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 4 0 const inherit (const 0 0 1 0))))
 (elbowLink2 materialList1
   ((var 0 3 2 0) (const 0.05 0.05 1 0) (const )" +
         std::to_string(forearm) + " " + std::to_string(forearm) + R"( 1 0) (const 0.05 0.05 1 0) (const 0.003 0.003 1 0))
   ((1 5 0 const inherit (const 0 0 1 0))))
 (simpleTool ((const 0.05 0.05 1 0)) nil)
))";
}

// the kinematic arm_path task turning the tool a quarter turn about the vertical through the
// waist, from where it is at the design's zero pose
Task quarter_turn_task(const Design& probe) {
  Task t = test::bundled_task("arm_path");
  const Pose home = test::zero_pose_tcp(probe);
  const Eigen::AngleAxisd turn(M_PI / 2, Eigen::Vector3d::UnitZ());
  const Eigen::Quaterniond q0(home.linear()), q1 = Eigen::Quaterniond(turn) * q0;
  t.paths.at(0).spec.points = {test::via(true, home.translation(), q0), test::via(true, turn * home.translation(), q1)};
  return t;
}

Design folded_design(double forearm, int check_self) {
  const Configuration arm = parse_configuration(folded_arm(forearm), "folded.l");
  Task t = quarter_turn_task(test::prepare(test::bundled_task("arm_path"), arm));
  t.collisions.check_self = check_self;
  return test::prepare(t, arm);
}

// the arm_path design and its reference evaluation, to check that a workspace still works
const Design& reference_design() {
  static const Design d = test::prepare(test::bundled_task("arm_path"), test::bundled_robot("arm_path"));
  return d;
}

void expect_workspace_still_works(Workspace& ws) {
  const Evaluation e = evaluate(reference_design(), ws);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed);
  EXPECT_EQ(e.steps, 815);
}

void expect_failed(const Evaluation& e) {
  EXPECT_EQ(e.status, Evaluation::Status::Failed);
  EXPECT_FALSE(e.completed);
  for (const auto& info : metric_infos()) EXPECT_TRUE(std::isnan(e.value(info.id, info.natural))) << info.name;
}

// (a) numerical explosions in dynamic simulation

TEST(EvaluateFaults, HugeTimeStepsBlowUpTheDynamicSimulation) {
  Task task = test::bundled_task("payload_lift");
  const Configuration robot = test::bundled_robot("payload_lift");
  for (double dt : {0.2, 0.5}) {
    task.dt = dt;
    Workspace ws;
    const Evaluation e = evaluate(test::prepare(task, robot), ws);
    expect_failed(e);
    EXPECT_TRUE(starts_with(e.reason, "unstable: MuJoCo reported bad")) << e.reason;
    EXPECT_NE(e.reason.find(" at t = "), std::string::npos) << e.reason;
    EXPECT_LE(e.steps, 3);
  }
  task.dt = 0.2;
  EXPECT_EQ(test::run(test::prepare(task, robot)).reason, "unstable: MuJoCo reported badqvel x1 (last info 1) at t = 0.400000");
}

TEST(EvaluateFaults, NonFiniteControllerGainsFailTheEvaluation) {
  Task task = test::bundled_task("payload_lift");
  task.pid.kp = std::numeric_limits<double>::quiet_NaN();
  Workspace ws;
  const Evaluation e = evaluate(test::prepare(task, test::bundled_robot("payload_lift")), ws);
  expect_failed(e);
  EXPECT_EQ(e.reason, "non-finite state in the joint controller");
  expect_workspace_still_works(ws);
}

// (b) self-collisions, counted by checkSelfCollisions

TEST(EvaluateFaults, AFoldedArmCollidesWithItsOwnBase) {
  const Design all = folded_design(0.55, 0);
  ASSERT_TRUE(all.model) << all.error;
  const Evaluation e = test::run(all);
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_GT(e.steps, 20);
  // the tool stays inside the base plate the whole way round: every step collides
  EXPECT_EQ(metric(e, MetricId::Collision), static_cast<double>(e.steps));
  // the tool is two joints from the base: mode 1 ignores that pair, mode 2 every self-collision
  for (int mode : {1, 2}) {
    const Evaluation ignored = test::run(folded_design(0.55, mode));
    ASSERT_TRUE(ignored.ok()) << ignored.reason;
    EXPECT_EQ(metric(ignored, MetricId::Collision), 0) << "mode " << mode;
    EXPECT_EQ(ignored.steps, e.steps);
  }
  // through the floor as well: the world collides in every mode
  for (int mode : {0, 2}) EXPECT_GT(metric(test::run(folded_design(0.6, mode)), MetricId::Collision), 0);
}

// (c) MuJoCo errors and warnings

TEST(EvaluateFaults, AMujocoErrorFailsTheEvaluationAndTheWorkspaceRecovers) {
  // the payload_lift arm lowers the box into the floor. The compile ran at the contact-free
  // zero pose: with the smallest stack it accepts, the contact solver's first allocation
  // raises mju_error ("Stack overflow" in 2.2.2)
  const Configuration arm = test::bundled_robot("payload_lift");
  Task task = test::bundled_task("payload_lift");
  const Pose home = test::zero_pose_tcp(test::prepare(task, arm));
  const Eigen::Quaterniond q(home.linear());
  task.paths.at(0).spec.points = {test::via(true, home.translation(), q),
                                  test::via(true, home.translation() - Eigen::Vector3d(0, 0, 0.8), q)};
  const Design roomy = test::prepare(task, arm);
  const Evaluation fine = test::run(roomy);
  ASSERT_TRUE(fine.ok()) << fine.reason;
  EXPECT_GT(metric(fine, MetricId::Collision), 0);
  Design d;
  for (int n = 100; n < 5000 && !d.model; n += 10) d = test::with_size(roomy, "nstack", std::to_string(n));
  ASSERT_TRUE(d.model) << d.error;
  Workspace ws;
  const Evaluation e = evaluate(d, ws);
  expect_failed(e);
  EXPECT_EQ(e.reason, "MuJoCo error: Stack overflow");
  // the same design again gives the same failure; then a sound design in the same workspace
  EXPECT_EQ(evaluate(d, ws).reason, e.reason);
  expect_workspace_still_works(ws);
}

TEST(EvaluateFaults, FullContactBuffersFailADynamicEvaluation) {
  // five contacts at the zero pose (tool in plate and floor), room for one
  Design d = folded_design(0.6, 0);
  Task t = *d.task;
  t.dynamic = true;
  d = test::with_size(test::prepare(t, d.config), "nconmax", "1");
  ASSERT_TRUE(d.model) << d.error;
  const Evaluation full = test::run(d);
  expect_failed(full);
  EXPECT_TRUE(starts_with(full.reason, "MuJoCo ran out of contact or constraint room: contactfull x")) << full.reason;
  // room for the five contacts but not for their constraint rows (four each, pyramidal cones)
  d = folded_design(0.6, 0);
  d = test::with_size(test::prepare(t, d.config), "njmax", "8");
  ASSERT_TRUE(d.model) << d.error;
  const Evaluation e = test::run(d);
  expect_failed(e);
  EXPECT_TRUE(starts_with(e.reason, "MuJoCo ran out of contact or constraint room: cnstrfull x")) << e.reason;
  EXPECT_EQ(e.steps, 0);
}

TEST(EvaluateFaults, AKinematicEvaluationNeedsNoContactRoom) {
  // the same five contacts, kinematic: the collision check tests pairs without collecting
  // contacts, so its model has room for one and counts what a roomy model counts
  const Design d = folded_design(0.6, 0);
  ASSERT_FALSE(d.task->dynamic);
  ASSERT_EQ(d.model->get()->nconmax, 1);
  const Design roomy = test::with_size(d, "nconmax", "100");
  ASSERT_EQ(roomy.model->get()->nconmax, 100);
  const Evaluation tight = test::run(d), wide = test::run(roomy);
  ASSERT_TRUE(tight.ok()) << tight.reason;
  ASSERT_TRUE(wide.ok()) << wide.reason;
  EXPECT_GT(metric(tight, MetricId::Collision), 0);
  EXPECT_EQ(metric(tight, MetricId::Collision), metric(wide, MetricId::Collision));
  EXPECT_EQ(tight.steps, wide.steps);
}

TEST(EvaluateFaults, ADesignMujocoRejectsIsAFailedEvaluation) {
  const Design d = test::with_mjcf(reference_design(), "<option ", "<optoin ");
  ASSERT_FALSE(d.model);
  Workspace ws;
  const Evaluation e = evaluate(d, ws);
  expect_failed(e);
  EXPECT_EQ(e.reason, "MuJoCo rejected the design: " + d.error);
  EXPECT_NE(d.error.find("optoin"), std::string::npos) << d.error;
  expect_workspace_still_works(ws);
}

// (d) evaluations that would not finish

TEST(EvaluateFaults, WallClockLimitFailsTheEvaluation) {
  Task task = test::bundled_task("arm_path");
  task.max_realtime = 0.001;
  Workspace ws;
  double now = 0;
  ws.wall_clock = [&now] { return now += 0.0003; };  // 0.3 ms a look, every 64 steps: over at step 192
  const Evaluation e = evaluate(test::prepare(task, test::bundled_robot("arm_path")), ws);
  expect_failed(e);
  EXPECT_EQ(e.reason, "maxRealtime exceeded (0.001000 s of wall clock)");
  EXPECT_EQ(e.steps, 192);
  ws.wall_clock = steady_seconds;
  expect_workspace_still_works(ws);
}

TEST(EvaluateFaults, AWeakArmRunsIntoTheSimTimeout) {
  const Task task = test::bundled_task("payload_lift");
  const Evaluation e = test::run(test::prepare(task, test::bundled_robot("payload_lift", "robot_weak.l")));
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_FALSE(e.completed);
  EXPECT_EQ(e.reason, "simTimeout reached");
  EXPECT_EQ(e.steps, 2000);
  EXPECT_EQ(metric(e, MetricId::PathCompletion), 0);
  EXPECT_GT(metric(e, MetricId::ActuatorSaturation, MetricMode::Max), 10);
}

TEST(EvaluateFaults, AnUnreachablePointGetsTheArmStuck) {
  Task task = test::bundled_task("arm_path");
  for (auto& p : task.paths.at(0).spec.points) p.position = Eigen::Vector3d(3, 0, 0.6);
  const Evaluation e = test::run(test::prepare(task, test::bundled_robot("arm_path")));
  ASSERT_TRUE(e.ok()) << e.reason;
  EXPECT_FALSE(e.completed);
  EXPECT_TRUE(starts_with(e.reason, "stuck: the tools stopped short of their paths at t = ")) << e.reason;
  EXPECT_LT(e.sim_time, task.sim_timeout);
  EXPECT_EQ(metric(e, MetricId::PathCompletion), 0);
}

}  // namespace
}  // namespace d2k
