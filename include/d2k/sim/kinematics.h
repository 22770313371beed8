// Forward kinematics without the geoms. mj_kinematics places every geom, and on our robots
// (four or five geoms a body) that is most of its cost; a kinematic evaluation needs geom poses
// only where two bodies come close (any_contact in contact_pairs.h places those itself).
#pragma once

#include <mujoco/mujoco.h>

namespace d2k {

// what mj_kinematics computes at d->qpos, bit for bit, except the geoms: the bodies (xpos,
// xquat, xmat), their inertial frames (xipos, ximat), joint anchors and axes (xanchor, xaxis)
// and sites; quaternions in qpos and mocap_quat are normalized as MuJoCo does. geom_xpos and
// geom_xmat keep what they held.
void body_kinematics(const mjModel* m, mjData* d);

}  // namespace d2k
