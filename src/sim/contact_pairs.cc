// The geom pairs a design's collision check tests, and their broad phase, found once per design
// instead of every step; MuJoCo's own filters are mujoco_may_collide (src/sim/mujoco222/).
#include "d2k/sim/contact_pairs.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "d2k/sim/task.h"
#include "mujoco_seam.h"

namespace d2k {

bool counts_as_collision(const std::vector<int>& robot_body, const std::vector<std::vector<int>>& body_distance,
                         int check_self, int b1, int b2) {
  const bool r1 = robot_body[b1], r2 = robot_body[b2];
  if (!r1 && !r2) return false;
  if (r1 && r2) {
    if (check_self == 2) return false;
    if (check_self == 1 && body_distance[b1][b2] <= 2) return false;
  }
  return true;
}

namespace {

// a geom pair sorted by the group of each geom: its body, or the geom itself in the world
using KeyedPair = std::pair<std::pair<int, int>, GeomPair>;

int group_key(const mjModel* m, int g) { return m->geom_bodyid[g] == 0 ? -1 - g : m->geom_bodyid[g]; }

// every geom pair that counts and that MuJoCo would test, with its narrow phase and reach
std::vector<KeyedPair> keyed_pairs(const mjModel* m, const std::vector<int>& robot_body,
                                   const std::vector<std::vector<int>>& body_distance, int check_self) {
  std::vector<KeyedPair> found;
  for (int g1 = 0; g1 < m->ngeom; ++g1) {
    for (int g2 = g1 + 1; g2 < m->ngeom; ++g2) {
      int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
      if (b1 == b2) continue;
      if (b1 > b2) std::swap(b1, b2);
      if (!counts_as_collision(robot_body, body_distance, check_self, b1, b2)) continue;
      if (!mujoco_may_collide(m, g1, g2)) continue;
      GeomPair p;
      p.g1 = g1;
      p.g2 = g2;
      if (m->geom_type[p.g1] > m->geom_type[p.g2]) std::swap(p.g1, p.g2);
      p.collide = mjCOLLISIONFUNC[m->geom_type[p.g1]][m->geom_type[p.g2]];
      if (!p.collide) continue;
      p.margin = (m->opt.enableflags & mjENBL_OVERRIDE) ? m->opt.o_margin
                                                         : std::max(m->geom_margin[p.g1], m->geom_margin[p.g2]);
      const mjtNum r1 = m->geom_rbound[p.g1], r2 = m->geom_rbound[p.g2];
      p.reach = r1 > 0 && r2 > 0 ? r1 + r2 + p.margin : 0;
      const int k1 = group_key(m, g1), k2 = group_key(m, g2);
      found.push_back({{std::min(k1, k2), std::max(k1, k2)}, p});
    }
  }
  std::stable_sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return found;
}

// a group: a sphere around the group's geoms in the pairs (none for a plane or a geom without bounds)
ContactGroup contact_group(const mjModel* m, int key, const std::vector<KeyedPair>& found) {
  ContactGroup gr;
  std::vector<int> geoms;
  if (key < 0) {
    geoms.push_back(-1 - key);
    if (m->geom_type[geoms[0]] == mjGEOM_PLANE) gr.plane = geoms[0];
  } else {
    gr.body = key;
    for (const auto& f : found)
      for (int g : {f.second.g1, f.second.g2})
        if (m->geom_bodyid[g] == key) geoms.push_back(g);
  }
  mjtNum lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int g : geoms)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], m->geom_pos[3 * g + k]);
      hi[k] = std::max(hi[k], m->geom_pos[3 * g + k]);
    }
  for (int k = 0; k < 3; ++k) gr.centre[k] = (lo[k] + hi[k]) / 2;
  for (int g : geoms) {
    const mjtNum* x = m->geom_pos + 3 * g;
    const mjtNum dx = x[0] - gr.centre[0], dy = x[1] - gr.centre[1], dz = x[2] - gr.centre[2];
    const mjtNum bound = m->geom_rbound[g] > 0 ? m->geom_rbound[g] : INFINITY;
    gr.radius = std::max(gr.radius, std::sqrt(dx * dx + dy * dy + dz * dz) + bound + m->geom_margin[g]);
  }
  // rounding must not make the group's sphere smaller than its geoms' spheres
  gr.radius = gr.radius * (1 + 1e-9) + 1e-12;
  return gr;
}

// the broad-phase test of group pair i: against a plane, or of two spheres
void add_group_test(const mjModel* m, int i, CountedPairs& out) {
  const GroupPair& gp = out.group_pairs[i];
  const ContactGroup &a = out.groups[gp.group1], &b = out.groups[gp.group2];
  if ((a.plane >= 0) != (b.plane >= 0)) {
    PlaneTest t;
    const int plane = a.plane >= 0 ? a.plane : b.plane;
    // a world geom's pose is its model pose: the world body's frame is the identity
    mjtNum R[9];
    mju_quat2Mat(R, m->geom_quat + 4 * plane);
    for (int k = 0; k < 3; ++k) {
      t.point[k] = m->geom_pos[3 * plane + k];
      t.normal[k] = R[3 * k + 2];
    }
    t.group = a.plane >= 0 ? gp.group2 : gp.group1;
    t.radius = out.groups[t.group].radius;
    t.group_pair = i;
    out.plane_tests.push_back(t);
  } else {
    SphereTest t;
    t.group1 = gp.group1;
    t.group2 = gp.group2;
    const mjtNum reach = a.radius + b.radius;
    if (a.plane < 0 && std::isfinite(reach)) t.reach2 = reach * reach;
    t.group_pair = i;
    out.sphere_tests.push_back(t);
  }
}

}  // namespace

CountedPairs counted_geom_pairs(const mjModel* m, const std::vector<int>& robot_body,
                                const std::vector<std::vector<int>>& body_distance, const TaskCollisions& c) {
  CountedPairs out;
  if (!c.enabled || (m->opt.disableflags & (mjDSBL_CONSTRAINT | mjDSBL_CONTACT))) return out;
  const std::vector<KeyedPair> found = keyed_pairs(m, robot_body, body_distance, c.check_self);
  std::vector<int> keys;
  for (const auto& f : found) keys.insert(keys.end(), {f.first.first, f.first.second});
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  for (int key : keys) out.groups.push_back(contact_group(m, key, found));
  auto group_of = [&](int key) { return static_cast<int>(std::lower_bound(keys.begin(), keys.end(), key) - keys.begin()); };
  for (size_t i = 0; i < found.size(); ++i) {
    if (i == 0 || found[i].first != found[i - 1].first) {
      GroupPair gp;
      gp.group1 = group_of(found[i].first.first);
      gp.group2 = group_of(found[i].first.second);
      gp.begin = gp.end = static_cast<int>(i);
      out.group_pairs.push_back(gp);
    }
    out.pairs.push_back(found[i].second);
    out.group_pairs.back().end = static_cast<int>(i + 1);
  }
  for (size_t i = 0; i < out.group_pairs.size(); ++i) add_group_test(m, static_cast<int>(i), out);
  return out;
}

}  // namespace d2k
