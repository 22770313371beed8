// The kinematic collision check against MuJoCo's own: at random poses of real designs (an arm,
// an arm carrying a mesh payload, a mesh obstacle in the world, every checkSelfCollisions mode)
// any_contact over the counted pairs says exactly what mj_collision followed by a scan of its
// contacts for counted ones says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "d2k/sim/contact_pairs.h"
#include "d2k/sim/mujoco_seam.h"
#include "d2k/sim/kinematics.h"
#include "eval_fixture.h"

namespace d2k {
namespace {

// a 0.3 m cube of world obstacle next to the arms' bases, as a mesh
Polyhedron cube_obstacle(const Eigen::Vector3d& centre) {
  Polyhedron p;
  for (int i = 0; i < 8; ++i)
    p.points.push_back(centre + 0.15 * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  p.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return p;
}

// MuJoCo's answer: its contacts, filtered as the collision detector counts them
bool mujoco_says(const Design& d, mjData* data) {
  const mjModel* m = d.model->get();
  mj_collision(m, data);
  EXPECT_EQ(data->warning[mjWARN_CONTACTFULL].number, 0) << "the reference needs room for every contact";
  for (int c = 0; c < data->ncon; ++c) {
    const int b1 = m->geom_bodyid[data->contact[c].geom1], b2 = m->geom_bodyid[data->contact[c].geom2];
    if (counts_as_collision(d.robot_body, d.body_distance, d.task->collisions.check_self, b1, b2)) return true;
  }
  return false;
}

// compares the answers at `poses` random joint positions within the limits; returns how
// many poses collided. any_contact runs twice: after mj_kinematics, and after body_kinematics
// with every geom pose poisoned, so that it must place each geom it tests itself (its scratch
// carried from pose to pose, as in an evaluation).
int compare_at_random_poses(const Design& d, int poses, unsigned seed) {
  const mjModel* m = d.model->get();
  MjDataPtr data = d.model->make_data(), lazy = d.model->make_data();
  ContactScratch full_scratch, lazy_scratch;
  std::mt19937 rng(seed);
  int colliding = 0;
  for (int k = 0; k < poses; ++k) {
    mj_resetData(m, data.get());
    for (const DesignDof& f : d.dofs) {
      if (!f.scalar) continue;
      const double lo = f.limited ? f.lower : -M_PI, hi = f.limited ? f.upper : M_PI;
      data->qpos[f.qpos] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    mju_copy(lazy->qpos, data->qpos, m->nq);
    std::fill(lazy->geom_xpos, lazy->geom_xpos + 3 * m->ngeom, std::nan(""));
    std::fill(lazy->geom_xmat, lazy->geom_xmat + 9 * m->ngeom, std::nan(""));
    mj_kinematics(m, data.get());
    body_kinematics(m, lazy.get());
    const bool ours = any_contact(m, data.get(), d.counted_pairs, full_scratch);
    const bool ours_placing_geoms = any_contact(m, lazy.get(), d.counted_pairs, lazy_scratch);
    const bool theirs = mujoco_says(d, data.get());
    EXPECT_EQ(ours, theirs) << "pose " << k;
    EXPECT_EQ(ours_placing_geoms, theirs) << "pose " << k << ", geoms placed by any_contact";
    colliding += theirs;
  }
  return colliding;
}

// the design compiled with room for every contact (a dynamic task's model), so that MuJoCo's
// own collision pass is a complete reference
Design roomy(Task t, const Configuration& robot) {
  t.dynamic = true;
  return test::prepare(t, robot);
}

TEST(ContactPairs, ArmAgreesWithMujocoInEveryMode) {
  Task t = test::bundled_task("arm_path");
  t.collisions.obstacles.push_back(cube_obstacle(Eigen::Vector3d(0.45, 0.0, 0.4)));
  for (int mode : {0, 1, 2}) {
    t.collisions.check_self = mode;
    const Design d = roomy(t, test::bundled_robot("arm_path"));
    ASSERT_TRUE(d.model) << d.error;
    const int colliding = compare_at_random_poses(d, 400, 7 + mode);
    // both answers occur often enough for the comparison to mean something
    EXPECT_GT(colliding, 40) << "mode " << mode;
    EXPECT_LT(colliding, 360) << "mode " << mode;
  }
}

TEST(ContactPairs, ArmWithMeshPayloadAgreesWithMujoco) {
  Task t = test::bundled_task("payload_lift");
  t.collisions.obstacles.push_back(cube_obstacle(Eigen::Vector3d(0.0, 0.5, 0.3)));
  for (int mode : {0, 1}) {
    t.collisions.check_self = mode;
    const Design d = roomy(t, test::bundled_robot("payload_lift"));
    ASSERT_TRUE(d.model) << d.error;
    ASSERT_GT(d.payload_body.at(0), 0);
    const int colliding = compare_at_random_poses(d, 400, 11 + mode);
    EXPECT_GT(colliding, 40) << "mode " << mode;
    EXPECT_LT(colliding, 360) << "mode " << mode;
  }
}

TEST(ContactPairs, CountedPairsLeaveOutWhatNeverCounts) {
  Task t = test::bundled_task("arm_path");
  const Configuration robot = test::bundled_robot("arm_path");
  t.collisions.check_self = 2;
  const Design none = test::prepare(t, robot);
  const mjModel* m = none.model->get();
  // without self-collisions only robot-world pairs remain: the floor (the base sits on it, welded
  // to the world, so its own geoms are out)
  ASSERT_FALSE(none.counted_pairs.pairs.empty());
  for (const GeomPair& p : none.counted_pairs.pairs) {
    const int b1 = m->geom_bodyid[p.g1], b2 = m->geom_bodyid[p.g2];
    EXPECT_NE(none.robot_body[b1], none.robot_body[b2]);
    // (on MuJoCo's own functions MuJoCo filters welded pairs itself, in mj_collision)
    if (mirrors_mujoco_internals()) {
      EXPECT_NE(m->body_weldid[b1], m->body_weldid[b2]);
    }
    EXPECT_LE(m->geom_type[p.g1], m->geom_type[p.g2]);
  }
  t.collisions.check_self = 0;
  EXPECT_GT(test::prepare(t, robot).counted_pairs.pairs.size(), none.counted_pairs.pairs.size());
  t.collisions.enabled = false;
  EXPECT_TRUE(test::prepare(t, robot).counted_pairs.pairs.empty());
}

// the flat bounding tests cover every group pair once, a plane's with the pose MuJoCo gives it
TEST(ContactPairs, BoundingTestsCoverEveryGroupPairOnceWithThePlanesWorldPoses) {
  Task t = test::bundled_task("arm_path");
  t.collisions.obstacles.push_back(cube_obstacle(Eigen::Vector3d(0.45, 0.0, 0.4)));
  const Design d = test::prepare(t, test::bundled_robot("arm_path"));
  const mjModel* m = d.model->get();
  MjDataPtr data = d.model->make_data();
  mj_kinematics(m, data.get());
  const CountedPairs& c = d.counted_pairs;
  std::vector<int> seen(c.group_pairs.size(), 0);
  for (const SphereTest& s : c.sphere_tests) {
    ++seen.at(s.group_pair);
    EXPECT_EQ(s.group1, c.group_pairs[s.group_pair].group1);
    EXPECT_EQ(s.group2, c.group_pairs[s.group_pair].group2);
  }
  ASSERT_FALSE(c.plane_tests.empty()) << "the floor";
  for (const PlaneTest& p : c.plane_tests) {
    ++seen.at(p.group_pair);
    const GroupPair& gp = c.group_pairs[p.group_pair];
    const int plane = std::max(c.groups[gp.group1].plane, c.groups[gp.group2].plane);
    ASSERT_GE(plane, 0);
    EXPECT_EQ(c.groups[p.group].plane, -1);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(p.point[k], data->geom_xpos[3 * plane + k]);
      EXPECT_EQ(p.normal[k], data->geom_xmat[9 * plane + 3 * k + 2]);
    }
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

}  // namespace
}  // namespace d2k
