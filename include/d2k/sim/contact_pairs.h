// The geom pairs whose contact the task's collisionDetector counts, and a test of them.
// A kinematic evaluation only needs to know whether any counted pair touches, not the
// contacts themselves: testing the counted pairs with MuJoCo's own narrow phase, stopping at
// the first contact, gives mj_collision's answer at a fraction of its cost (its broad phase
// over every body is most of a kinematic step's time).
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace d2k {

struct TaskCollisions;

// one pair as MuJoCo's mj_collideGeoms orders it (geom_type[g1] <= geom_type[g2])
struct GeomPair {
  int g1 = 0, g2 = 0;
  mjtNum margin = 0;    // contact margin of the pair
  mjtNum reach = 0;     // bounding-sphere radii plus margin; 0: no sphere test (a plane)
  mjfCollision collide = nullptr;
};

// the geoms of one body in the pairs, within a sphere fixed in the body; each world geom is a
// group of its own (a plane has no sphere)
struct ContactGroup {
  int body = 0;
  int plane = -1;          // the world plane geom this group is, or -1
  mjtNum centre[3] = {0, 0, 0};  // m, body frame
  mjtNum radius = 0;       // m, with the largest geom margin
};

// the geom pairs between two groups, pairs[begin, end)
struct GroupPair {
  int group1 = 0, group2 = 0;
  int begin = 0, end = 0;
};

// a group pair's geoms may touch unless the groups' spheres are apart
struct SphereTest {
  int group1 = 0, group2 = 0;
  mjtNum reach2 = INFINITY;  // m^2, the squared sum of the radii; infinite: never apart (a plane pair, an unbounded geom)
  int group_pair = 0;        // index in group_pairs
};

// a group pair's geoms may touch unless the sphere of its group is above its world plane by more than the radius
struct PlaneTest {
  mjtNum point[3] = {0, 0, 0};   // m, world: the plane geom's position
  mjtNum normal[3] = {0, 0, 1};  // unit, world: its z axis
  mjtNum radius = 0;             // m, the other group's (may be infinite)
  int group = 0;                 // the other group
  int group_pair = 0;            // index in group_pairs
};

struct CountedPairs {
  std::vector<ContactGroup> groups;
  std::vector<GroupPair> group_pairs;
  std::vector<GeomPair> pairs;  // by group pair
  // every group pair's bounding test exactly once, in one of the lists: flat loops without
  // per-pair branches (world planes do not move, so their poses are the model's)
  std::vector<SphereTest> sphere_tests;
  std::vector<PlaneTest> plane_tests;
};

// whether a contact between two bodies counts as a collision: one of them belongs to the
// robot (or what it carries), and self-collisions count as checkSelfCollisions says
// (0 all, 1 not between bodies one or two joints apart, 2 none)
bool counts_as_collision(const std::vector<int>& robot_body, const std::vector<std::vector<int>>& body_distance,
                         int check_self, int b1, int b2);

// every geom pair mj_collision could report a contact for (same filters: contype and
// conaffinity, weld bodies and their parents, <exclude>, a collision function for the types)
// that counts as a collision, grouped by body
CountedPairs counted_geom_pairs(const mjModel* m, const std::vector<int>& robot_body,
                                const std::vector<std::vector<int>>& body_distance, const TaskCollisions& c);

// what any_contact reuses from call to call (one per evaluation, like its mjData)
struct ContactScratch {
  std::vector<mjtNum> centre;    // 3 per group: its sphere's centre in the world (m)
  std::vector<unsigned> placed;  // per geom: the call that last wrote its geom_xpos
  std::vector<unsigned> turned;  // per geom: the call that last wrote its geom_xmat
  std::vector<int> near;         // the group pairs whose bounding tests passed in this call
  unsigned call = 0;             // calls so far
};

// true when one of the pairs is in contact at d's body poses (after body_kinematics or
// mj_kinematics); the same answer as mj_kinematics and mj_collision followed by a scan of its
// contacts for counted ones. Groups whose spheres are apart skip their geom pairs; the geoms it
// does test get their poses computed here, as mj_kinematics would (the others' are left as
// they were).
bool any_contact(const mjModel* m, mjData* d, const CountedPairs& pairs, ContactScratch& scratch);

}  // namespace d2k
