// any_contact by MuJoCo's own collision detection: the side of the MuJoCo version seam
// (src/sim/mujoco_seam.h) for a MuJoCo other than 2.2.2, built with -DD2K_MUJOCO_FUNCTIONS=ON.
// MuJoCo filters the pairs itself, so every counted pair is kept and the contacts mj_collision
// finds are looked up among them.
#include <algorithm>

#include "../mujoco_seam.h"
#include "d2k/sim/contact_pairs.h"

namespace d2k {

bool mujoco_may_collide(const mjModel*, int, int) { return true; }

bool any_contact(const mjModel* m, mjData* d, const CountedPairs& counted, ContactScratch&) {
  if (counted.pairs.empty()) return false;
  // needs the geoms placed: body_kinematics is mj_kinematics on this side of the seam
  mj_collision(m, d);
  for (int i = 0; i < d->ncon; ++i) {
    const int g1 = std::min(d->contact[i].geom1, d->contact[i].geom2);
    const int g2 = std::max(d->contact[i].geom1, d->contact[i].geom2);
    for (const GeomPair& p : counted.pairs) {
      if (std::min(p.g1, p.g2) == g1 && std::max(p.g1, p.g2) == g2) return true;
    }
  }
  return false;
}

}  // namespace d2k
