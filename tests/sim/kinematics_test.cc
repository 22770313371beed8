// body_kinematics, com_positions and site_jacobian against mj_kinematics, mj_comPos and
// mj_jacSite: at random poses every body, inertial frame, joint anchor and axis and site,
// subtree centre of mass, com-frame inertia, motion DOF and site Jacobian entry comes out as
// the same double, and the geoms are left alone. Real
// designs (a fixed arm, a rover with slide and hinge base joints) and a model with every joint
// type, several joints on one body, a mocap body and unnormalized quaternions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "d2k/mjcf/compiled_model.h"
#include "d2k/sim/kinematics.h"
#include "d2k/sim/mujoco_seam.h"
#include "eval_fixture.h"

namespace d2k {
namespace {

// a and b hold the same n doubles, bit for bit (the names say which field and element)
void expect_same(const char* field, const mjtNum* a, const mjtNum* b, int n) {
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(std::memcmp(a + i, b + i, sizeof(mjtNum)), 0) << field << "[" << i << "]: " << a[i] << " vs " << b[i];
  }
}

// random positions for every joint (quaternions deliberately not unit) and mocap body; runs
// both passes and compares them; returns how many values were compared
int compare_at_random_poses(const mjModel* m, int poses, unsigned seed) {
  MjDataPtr ours(mj_makeData(m)), theirs(mj_makeData(m));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3, 3);
  int compared = 0;
  for (int k = 0; k < poses; ++k) {
    mj_resetData(m, ours.get());
    for (int i = 0; i < m->nq; ++i) ours->qpos[i] = u(rng);
    for (int i = 0; i < 3 * m->nmocap; ++i) ours->mocap_pos[i] = u(rng);
    for (int i = 0; i < 4 * m->nmocap; ++i) ours->mocap_quat[i] = u(rng);
    // what body_kinematics must not touch
    for (int i = 0; i < 3 * m->ngeom; ++i) ours->geom_xpos[i] = -7.5;
    mj_resetData(m, theirs.get());
    mju_copy(theirs->qpos, ours->qpos, m->nq);
    mju_copy(theirs->mocap_pos, ours->mocap_pos, 3 * m->nmocap);
    mju_copy(theirs->mocap_quat, ours->mocap_quat, 4 * m->nmocap);
    body_kinematics(m, ours.get());
    com_positions(m, ours.get());
    mj_kinematics(m, theirs.get());
    mj_comPos(m, theirs.get());
    expect_same("qpos", ours->qpos, theirs->qpos, m->nq);
    expect_same("mocap_quat", ours->mocap_quat, theirs->mocap_quat, 4 * m->nmocap);
    expect_same("xpos", ours->xpos, theirs->xpos, 3 * m->nbody);
    expect_same("xquat", ours->xquat, theirs->xquat, 4 * m->nbody);
    expect_same("xmat", ours->xmat, theirs->xmat, 9 * m->nbody);
    expect_same("xipos", ours->xipos, theirs->xipos, 3 * m->nbody);
    expect_same("ximat", ours->ximat, theirs->ximat, 9 * m->nbody);
    expect_same("xanchor", ours->xanchor, theirs->xanchor, 3 * m->njnt);
    expect_same("xaxis", ours->xaxis, theirs->xaxis, 3 * m->njnt);
    expect_same("site_xpos", ours->site_xpos, theirs->site_xpos, 3 * m->nsite);
    expect_same("site_xmat", ours->site_xmat, theirs->site_xmat, 9 * m->nsite);
    // (on MuJoCo's own functions body_kinematics is mj_kinematics, which places the geoms)
    if (mirrors_mujoco_internals()) {
      for (int i = 0; i < 3 * m->ngeom; ++i) EXPECT_EQ(ours->geom_xpos[i], -7.5) << "geom_xpos[" << i << "]";
    }
    expect_same("subtree_com", ours->subtree_com, theirs->subtree_com, 3 * m->nbody);
    expect_same("cinert", ours->cinert, theirs->cinert, 10 * m->nbody);
    expect_same("cdof", ours->cdof, theirs->cdof, 6 * m->nv);
    compared += 3 * m->nq + 4 * 9 * m->nbody + 6 * m->njnt + 12 * m->nsite + 13 * m->nbody + 6 * m->nv;
    // each site's Jacobian, in a block of a taller matrix (leading dimension 8) whose other
    // rows must keep what they held
    const int ld = 8;
    std::vector<mjtNum> jac(ld * m->nv), jacp(3 * m->nv), jacr(3 * m->nv), ours_p(3 * m->nv), ours_r(3 * m->nv);
    for (int s = 0; s < m->nsite; ++s) {
      std::fill(jac.begin(), jac.end(), 99.0);
      site_jacobian(m, ours.get(), s, jac.data() + 1, ld);
      mj_jacSite(m, theirs.get(), jacp.data(), jacr.data(), s);
      for (int j = 0; j < m->nv; ++j) {
        EXPECT_EQ(jac[j * ld], 99.0) << "site " << s << ", row above the block, column " << j;
        EXPECT_EQ(jac[j * ld + 7], 99.0) << "site " << s << ", row below the block, column " << j;
        for (int k = 0; k < 3; ++k) {
          ours_p[k * m->nv + j] = jac[j * ld + 1 + k];
          ours_r[k * m->nv + j] = jac[j * ld + 4 + k];
        }
      }
      expect_same("site jacp", ours_p.data(), jacp.data(), 3 * m->nv);
      expect_same("site jacr", ours_r.data(), jacr.data(), 3 * m->nv);
      compared += 6 * m->nv;
    }
    if (::testing::Test::HasFailure()) break;
  }
  return compared;
}

TEST(BodyKinematics, ArmMatchesMujocoBitForBit) {
  const Design d = test::prepare(test::bundled_task("arm_path"), test::bundled_robot("arm_path"));
  ASSERT_TRUE(d.model) << d.error;
  EXPECT_GT(compare_at_random_poses(d.model->get(), 300, 1), 0);
}

TEST(BodyKinematics, RoverWithSlideAndHingeBaseMatchesMujoco) {
  const std::string dir = test::kSource + "/tests/data/base_search/";
  const Design d = test::prepare(read_task(dir + "eval.p"), read_configuration(dir + "rover_arm.l"));
  ASSERT_TRUE(d.model) << d.error;
  const mjModel* m = d.model->get();
  ASSERT_EQ(m->jnt_type[0], mjJNT_SLIDE);
  compare_at_random_poses(m, 300, 2);
}

TEST(BodyKinematics, EveryJointTypeAndMocapMatchMujoco) {
  // a free body; a body with slide + hinge + ball on one body, off-centre anchors; a mocap
  // body; a body in the same frame as its inertia (sameframe) and one with an offset site; a
  // massless fixed body (its subtree centre is its own frame) with a site nothing moves
  const char* xml = R"(<mujoco>
    <worldbody>
      <body name="free" pos="0.1 0.2 0.3">
        <freejoint/>
        <geom type="box" size="0.1 0.2 0.05" pos="0.05 0 0" quat="0.9 0.1 0.3 0.2"/>
        <body name="multi" pos="0.3 0 0.1" quat="0.7 0.7 0 0">
          <joint type="slide" axis="0.3 0.4 0.5" pos="0.02 0.01 0"/>
          <joint type="hinge" axis="1 1 0" pos="0.1 -0.05 0.02"/>
          <joint type="ball" pos="0 0.03 -0.04"/>
          <geom type="capsule" size="0.03 0.2" pos="0 0 0.2"/>
          <site name="tip" pos="0 0.01 0.4" quat="0.5 0.5 0.5 0.5"/>
          <body name="plain" pos="0 0 0.4">
            <geom type="sphere" size="0.05"/>
            <site name="centre"/>
          </body>
        </body>
      </body>
      <body name="target" mocap="true" pos="1 0 0">
        <geom type="sphere" size="0.05" contype="0" conaffinity="0"/>
      </body>
      <body name="empty" pos="0 1 0" quat="0.9 0 0.4 0">
        <site name="mark" pos="0.1 0 0"/>
      </body>
    </worldbody>
  </mujoco>)";
  const CompileResult r = compile_mjcf(xml);
  ASSERT_TRUE(r.model) << r.error;
  const mjModel* m = r.model->get();
  ASSERT_EQ(m->nmocap, 1);
  ASSERT_EQ(m->njnt, 4);
  compare_at_random_poses(m, 300, 3);
}

}  // namespace
}  // namespace d2k
