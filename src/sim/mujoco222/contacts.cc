// MuJoCo 2.2.2's collision filters (engine_collision_driver.c: mj_collision, mj_collideGeoms,
// mj_contactFilter) and a narrow phase that places only the geoms its pairs need, as
// mj_kinematics and mj_collision would: the d2k side of the MuJoCo version seam
// (docs/mujoco.md). -DD2K_MUJOCO_FUNCTIONS=ON builds src/sim/mujoco_functions/ instead.
#include <algorithm>
#include <cmath>
#include <utility>

#include "../mujoco_seam.h"
#include "d2k/sim/contact_pairs.h"

static_assert(mjVERSION_HEADER == 222, "these mirror MuJoCo 2.2.2's internals: configure with -DD2K_MUJOCO_FUNCTIONS=ON");

namespace d2k {
namespace {

bool excluded(const mjModel* m, int b1, int b2) {
  const int signature = ((b1 + 1) << 16) + (b2 + 1);  // b1 < b2, as MuJoCo signs body pairs
  for (int i = 0; i < m->nexclude; ++i)
    if (m->exclude_signature[i] == signature) return true;
  return false;
}

// mj_contactFilter: false when MuJoCo discards the pair before its narrow phase
bool passes_contact_filter(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1])) return false;
  const int w1 = m->body_weldid[m->geom_bodyid[g1]], w2 = m->body_weldid[m->geom_bodyid[g2]];
  if (w1 == w2) return false;
  const int p1 = m->body_weldid[m->body_parentid[w1]], p2 = m->body_weldid[m->body_parentid[w2]];
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && w1 && w2;
  return !(filter_parent && (w1 == p2 || w2 == p1));
}

}  // namespace

bool mujoco_may_collide(const mjModel* m, int g1, int g2) {
  int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
  if (b1 > b2) std::swap(b1, b2);
  return !excluded(m, b1, b2) && passes_contact_filter(m, g1, g2);
}

namespace {

// two points farther apart than reach
bool apart(const mjtNum* a, const mjtNum* b, mjtNum reach) {
  const mjtNum dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz > reach * reach;
}

// height of a point above a plane geom, along its normal (its pose computed)
mjtNum height_above(const mjData* d, int plane, const mjtNum* x) {
  const mjtNum* p = d->geom_xpos + 3 * plane;
  const mjtNum* z = d->geom_xmat + 9 * plane;
  return (x[0] - p[0]) * z[2] + (x[1] - p[1]) * z[5] + (x[2] - p[2]) * z[8];
}

// geom poses computed at most once per call, and only for the geoms a test needs
class GeomPoses {
 public:
  GeomPoses(const mjModel* m, mjData* d, ContactScratch& s) : m_(m), d_(d), s_(s) {}
  // geom_xpos of g
  const mjtNum* position(int g) {
    if (s_.placed[g] != s_.call) {
      mj_local2Global(d_, d_->geom_xpos + 3 * g, nullptr, m_->geom_pos + 3 * g, nullptr, m_->geom_bodyid[g],
                      m_->geom_sameframe[g]);
      s_.placed[g] = s_.call;
    }
    return d_->geom_xpos + 3 * g;
  }
  // geom_xpos and geom_xmat of g
  void pose(int g) {
    position(g);
    if (s_.turned[g] != s_.call) {
      mj_local2Global(d_, nullptr, d_->geom_xmat + 9 * g, nullptr, m_->geom_quat + 4 * g, m_->geom_bodyid[g],
                      m_->geom_sameframe[g]);
      s_.turned[g] = s_.call;
    }
  }

 private:
  const mjModel* m_;
  mjData* d_;
  ContactScratch& s_;
};

// the group's sphere centre in the world
void world_centre(const mjData* d, const ContactGroup& g, mjtNum* out) {
  const mjtNum* x = d->xpos + 3 * g.body;
  const mjtNum* R = d->xmat + 9 * g.body;
  for (int k = 0; k < 3; ++k) out[k] = x[k] + R[3 * k] * g.centre[0] + R[3 * k + 1] * g.centre[1] + R[3 * k + 2] * g.centre[2];
}

}  // namespace

bool any_contact(const mjModel* m, mjData* d, const CountedPairs& counted, ContactScratch& s) {
  if (s.placed.size() != static_cast<size_t>(m->ngeom)) {
    s.placed.assign(m->ngeom, 0);
    s.turned.assign(m->ngeom, 0);
    s.call = 0;
  }
  s.centre.resize(3 * counted.groups.size());
  ++s.call;
  for (size_t i = 0; i < counted.groups.size(); ++i) world_centre(d, counted.groups[i], s.centre.data() + 3 * i);
  // the group pairs not proven apart, collected without a branch per pair (a NaN centre
  // proves nothing: its pair is tested)
  s.near.resize(counted.group_pairs.size());
  const mjtNum* c = s.centre.data();
  int n_near = 0;
  for (const SphereTest& t : counted.sphere_tests) {
    const mjtNum *a = c + 3 * t.group1, *b = c + 3 * t.group2;
    const mjtNum dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    s.near[n_near] = t.group_pair;
    n_near += !(dx * dx + dy * dy + dz * dz > t.reach2);
  }
  for (const PlaneTest& t : counted.plane_tests) {
    const mjtNum* x = c + 3 * t.group;
    const mjtNum height = (x[0] - t.point[0]) * t.normal[0] + (x[1] - t.point[1]) * t.normal[1] + (x[2] - t.point[2]) * t.normal[2];
    s.near[n_near] = t.group_pair;
    n_near += !(height > t.radius);
  }
  GeomPoses poses(m, d, s);
  mjContact con[mjMAXCONPAIR];
  for (int k = 0; k < n_near; ++k) {
    const GroupPair& gp = counted.group_pairs[s.near[k]];
    for (int i = gp.begin; i < gp.end; ++i) {
      const GeomPair& p = counted.pairs[i];
      const mjtNum* x2 = poses.position(p.g2);
      if (p.reach > 0) {
        if (apart(poses.position(p.g1), x2, p.reach)) continue;
      } else if (m->geom_type[p.g1] == mjGEOM_PLANE && m->geom_rbound[p.g2] > 0) {
        // a plane against a bounded geom: the geom's centre above the plane by more than its reach
        poses.pose(p.g1);
        if (height_above(d, p.g1, x2) > p.margin + m->geom_rbound[p.g2]) continue;
      }
      poses.pose(p.g1);
      poses.pose(p.g2);
      if (p.collide(m, d, con, p.g1, p.g2, p.margin) > 0) return true;
    }
  }
  return false;
}

}  // namespace d2k
