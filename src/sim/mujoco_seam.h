// The MuJoCo version seam (docs/mujoco.md): what d2k computes itself instead of calling
// MuJoCo, because MuJoCo 2.2.2 does more than an evaluation needs. src/sim/mujoco222/ mirrors
// 2.2.2's internals bit for bit and refuses to compile against another MuJoCo;
// -DD2K_MUJOCO_FUNCTIONS=ON builds src/sim/mujoco_functions/ instead, which calls MuJoCo's own
// functions (slower, and right for any MuJoCo). The rest of the seam is declared where it is
// used: body_kinematics, com_positions and site_jacobian (d2k/sim/kinematics.h), any_contact
// (d2k/sim/contact_pairs.h).
#pragma once

#include <mujoco/mujoco.h>

namespace d2k {

// false when MuJoCo would never test geoms g1 and g2 for contact (an excluded body pair,
// contype/conaffinity, one welded body, a parent and its child); with MuJoCo's own functions
// every pair may collide, and any_contact asks mj_collision
bool mujoco_may_collide(const mjModel* m, int g1, int g2);

}  // namespace d2k
