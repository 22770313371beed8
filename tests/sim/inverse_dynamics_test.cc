// joint_efforts against MuJoCo's own inverse dynamics (mj_comVel then mj_rne with qacc) at
// random states: the bundled arm and payload robots, the mobile bases of tests/data/base_search,
// and a handwritten model with every joint type, several joints in one body, a welded and a
// mocap body, with gravity and without. Each comparison also measures how much the velocity,
// acceleration and gravity terms weigh in MuJoCo's answer, so that leaving one out (or getting
// it wrong) could not pass.
#include "d2k/sim/inverse_dynamics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "eval_fixture.h"

namespace d2k {
namespace {

constexpr double kTolerance = 1e-12;  // of max(1, |effort|), per dof
constexpr int kStates = 200;

// per dof, |a - b| / max(1, |b|), the largest
double worst_relative(const std::vector<mjtNum>& a, const std::vector<mjtNum>& b) {
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(1.0, std::abs(b[i])));
  return worst;
}

// MuJoCo's efforts at d's positions with these rates
std::vector<mjtNum> mujoco_efforts(const mjModel* m, mjData* d, const std::vector<mjtNum>& qvel,
                                   const std::vector<mjtNum>& qacc) {
  std::copy(qvel.begin(), qvel.end(), d->qvel);
  std::copy(qacc.begin(), qacc.end(), d->qacc);
  std::vector<mjtNum> tau(m->nv);
  mj_comVel(m, d);
  mj_rne(m, d, 1, tau.data());
  return tau;
}

struct Comparison {
  double worst_error = 0;     // joint_efforts against MuJoCo, relative as kTolerance
  double velocity_terms = 0;  // largest change from setting qvel to 0, relative the same way
  double acceleration_terms = 0;  // from setting qacc to 0
  double gravity_terms = 0;   // from setting qvel and qacc to 0 (what is left is gravity)
};

// random positions (unit quaternions for ball and free joints), rates and accelerations
Comparison compare_at_random_states(const mjModel* m, unsigned seed) {
  MjDataPtr data(mj_makeData(m));
  mjData* d = data.get();
  const InverseDynamicsPlan plan = plan_inverse_dynamics(m);
  InverseDynamicsScratch scratch = make_inverse_dynamics_scratch(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const std::vector<mjtNum> zero(m->nv, 0.0);
  std::vector<mjtNum> qvel(m->nv), qacc(m->nv), ours(m->nv);
  Comparison c;
  for (int s = 0; s < kStates; ++s) {
    for (int j = 0; j < m->njnt; ++j) {
      mjtNum* q = d->qpos + m->jnt_qposadr[j];
      switch (m->jnt_type[j]) {
        case mjJNT_FREE:
          for (int k = 0; k < 3; ++k) q[k] = 2 * unit(rng);
          q += 3;
          [[fallthrough]];
        case mjJNT_BALL:
          for (int k = 0; k < 4; ++k) q[k] = unit(rng);
          mju_normalize4(q);
          break;
        case mjJNT_SLIDE:
          q[0] = 0.5 * unit(rng);
          break;
        default:
          q[0] = 3.2 * unit(rng);
      }
    }
    for (int i = 0; i < m->nv; ++i) {
      qvel[i] = 3 * unit(rng);   // rad/s or m/s
      qacc[i] = 10 * unit(rng);  // rad/s^2 or m/s^2
    }
    mj_kinematics(m, d);
    mj_comPos(m, d);
    joint_efforts(m, plan, d, qvel.data(), qacc.data(), scratch, ours.data());
    const std::vector<mjtNum> tau = mujoco_efforts(m, d, qvel, qacc);
    c.worst_error = std::max(c.worst_error, worst_relative(ours, tau));
    c.velocity_terms = std::max(c.velocity_terms, worst_relative(mujoco_efforts(m, d, zero, qacc), tau));
    c.acceleration_terms = std::max(c.acceleration_terms, worst_relative(mujoco_efforts(m, d, qvel, zero), tau));
    c.gravity_terms = std::max(c.gravity_terms, worst_relative(mujoco_efforts(m, d, zero, zero), zero));
  }
  return c;
}

// the terms a model has: each weighs far more than the tolerance, so a wrong one fails
struct Terms {
  bool velocity = true;  // Coriolis and centrifugal
  bool gravity = true;
};

void expect_matches(const mjModel* m, Terms terms = {}) {
  const Comparison c = compare_at_random_states(m, 7);
  EXPECT_LE(c.worst_error, kTolerance);
  EXPECT_GT(c.acceleration_terms, 1e-3);
  if (terms.velocity) {
    EXPECT_GT(c.velocity_terms, 1e-3);
  }
  if (terms.gravity) {
    EXPECT_GT(c.gravity_terms, 1e-3);
  } else {
    EXPECT_LE(c.gravity_terms, 1e-12);
  }
}

void expect_design_matches(const Task& task, const Configuration& config) {
  const Design d = test::prepare(task, config);
  ASSERT_TRUE(d.model) << d.error;
  expect_matches(d.model->get());
}

TEST(InverseDynamics, ArmMatchesMujoco) {
  expect_design_matches(test::bundled_task("arm_path"), test::bundled_robot("arm_path"));
}

TEST(InverseDynamics, PayloadRobotMatchesMujoco) {
  expect_design_matches(test::bundled_task("payload_lift"), test::bundled_robot("payload_lift"));
}

TEST(InverseDynamics, MobileBasesMatchMujoco) {
  const std::string dir = test::kSource + "/tests/data/base_search/";
  const Task task = read_task(dir + "eval.p");
  // the rigid mast turns about its own axis on a level base: no velocity or gravity terms
  for (const auto& [robot, terms] : {std::pair{"mast.l", Terms{false, false}}, std::pair{"rover_arm.l", Terms{}}}) {
    SCOPED_TRACE(robot);
    const Design d = test::prepare(task, read_configuration(dir + robot));
    ASSERT_TRUE(d.model) << d.error;
    const mjModel* m = d.model->get();
    // the rover base: slides and a hinge in the base's bodies
    int slides = 0;
    for (int j = 0; j < m->njnt; ++j) slides += m->jnt_type[j] == mjJNT_SLIDE;
    EXPECT_GE(slides, 2);
    expect_matches(m, terms);
  }
}

// every joint type; a body with a slide and a hinge, one with a hinge and a ball; a body
// welded to its parent, with a jointed child; a mocap body
const char* const kEveryJoint = R"(
<mujoco>
  <option gravity="0.3 -0.2 -9.81"><flag gravity="GRAVITY"/></option>
  <worldbody>
    <body name="floating" pos="0 0 1">
      <freejoint/>
      <geom type="box" size="0.1 0.2 0.05" mass="2"/>
      <body name="shoulder" pos="0.2 0 0">
        <joint type="ball"/>
        <geom type="capsule" fromto="0 0 0 0.3 0.05 0" size="0.03" mass="0.7"/>
        <body name="telescope" pos="0.3 0 0">
          <joint type="slide" axis="1 0 0"/>
          <joint type="hinge" axis="0 1 1" pos="0.01 0 0"/>
          <geom type="sphere" size="0.05" pos="0.05 0.02 0" mass="0.4"/>
          <body name="welded" pos="0.1 0 0" euler="0.3 0.2 0.1">
            <geom type="box" size="0.04 0.02 0.06" pos="0.02 0 0.01" mass="0.3"/>
            <body name="wrist" pos="0.1 0.02 0">
              <joint type="hinge" axis="1 0 0" pos="0 0.02 0"/>
              <joint type="ball"/>
              <inertial pos="0.03 0.01 -0.02" mass="0.25" fullinertia="0.002 0.003 0.004 0.0002 -0.0003 0.0001"/>
            </body>
          </body>
        </body>
      </body>
    </body>
    <body name="pedestal" pos="1 0 0">
      <joint type="hinge" axis="0 0 1"/>
      <geom type="cylinder" size="0.05 0.2" mass="1.5"/>
      <body name="carriage" pos="0 0 0.2">
        <joint type="slide" axis="0 1 0"/>
        <geom type="box" size="0.05 0.05 0.05" mass="0.5"/>
      </body>
    </body>
    <body name="target" mocap="true" pos="0 1 0">
      <geom type="sphere" size="0.05" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>
)";

CompileResult compile_every_joint(const std::string& gravity) {
  std::string xml = kEveryJoint;
  xml.replace(xml.find("GRAVITY"), 7, gravity);
  return compile_mjcf(xml);
}

TEST(InverseDynamics, EveryJointTypeMatchesMujoco) {
  const CompileResult r = compile_every_joint("enable");
  ASSERT_TRUE(r.model) << r.error;
  const mjModel* m = r.model->get();
  ASSERT_EQ(m->nv, 6 + 3 + 2 + 4 + 2);
  expect_matches(m);
}

TEST(InverseDynamics, WithoutGravityMatchesMujoco) {
  const CompileResult r = compile_every_joint("disable");
  ASSERT_TRUE(r.model) << r.error;
  expect_matches(r.model->get(), {true, false});
}

TEST(InverseDynamics, LeavesMujocoVelocitiesAlone) {
  // documented: cvel and cdof_dot are mj_comVel's, which joint_efforts does not replace
  const CompileResult r = compile_every_joint("enable");
  ASSERT_TRUE(r.model) << r.error;
  const mjModel* m = r.model->get();
  MjDataPtr data(mj_makeData(m));
  mjData* d = data.get();
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0.1 * (i + 1);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  const std::vector<mjtNum> cvel(d->cvel, d->cvel + 6 * m->nbody), cdof_dot(d->cdof_dot, d->cdof_dot + 6 * m->nv);
  const InverseDynamicsPlan plan = plan_inverse_dynamics(m);
  InverseDynamicsScratch scratch = make_inverse_dynamics_scratch(m);
  std::vector<mjtNum> qvel(m->nv, -0.5), qacc(m->nv, 2.0), efforts(m->nv);
  joint_efforts(m, plan, d, qvel.data(), qacc.data(), scratch, efforts.data());
  EXPECT_EQ(std::vector<mjtNum>(d->cvel, d->cvel + 6 * m->nbody), cvel);
  EXPECT_EQ(std::vector<mjtNum>(d->cdof_dot, d->cdof_dot + 6 * m->nv), cdof_dot);
}

}  // namespace
}  // namespace d2k
