// Forward kinematics without the geoms, the centre-of-mass frames and site Jacobians, as
// MuJoCo computes them, bit for bit, at a fraction of the cost. mj_kinematics places every geom,
// and on our robots (four or five geoms a body) that is most of its cost; a kinematic
// evaluation needs geom poses only where two bodies come close (any_contact in contact_pairs.h
// places those itself). mj_comPos and mj_jacSite spend most of theirs calling three-element
// vector functions and clearing arrays.
#pragma once

#include <mujoco/mujoco.h>

namespace d2k {

// what mj_kinematics computes at d->qpos, bit for bit, except the geoms: the bodies (xpos,
// xquat, xmat), their inertial frames (xipos, ximat), joint anchors and axes (xanchor, xaxis)
// and sites; quaternions in qpos and mocap_quat are normalized as MuJoCo does. geom_xpos and
// geom_xmat keep what they held.
void body_kinematics(const mjModel* m, mjData* d);

// what mj_comPos computes from the body poses, bit for bit: subtree centres of mass
// (subtree_com), inertias in the frame at the root's subtree centre (cinert) and motion DOFs
// (cdof)
void com_positions(const mjModel* m, mjData* d);

// mj_jacSite's Jacobian of site `site`, bit for bit, as a 6 x nv column-major block with
// leading dimension ld >= 6 (so it can sit in a taller stacked Jacobian): DOF j's column is
// jac[j * ld .. j * ld + 5], its linear part (jacp) then its angular part (jacr). Needs
// com_positions (or mj_comPos) at the current pose.
void site_jacobian(const mjModel* m, const mjData* d, int site, mjtNum* jac, int ld);

}  // namespace d2k
