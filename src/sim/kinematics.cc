// The body pass of MuJoCo 2.2.2's mj_kinematics (engine_core_smooth.c), with MuJoCo's own
// vector functions in MuJoCo's order so that every result is the same double.
#include "d2k/sim/kinematics.h"

namespace d2k {
namespace {

void set_identity(mjtNum* mat) {
  mju_zero(mat, 9);
  mat[0] = mat[4] = mat[8] = 1;
}

// the frame of body b from its parent's frame and its joints
void place_body(const mjModel* m, mjData* d, int b) {
  mjtNum pos[3], quat[4];
  const int first = m->body_jntadr[b];
  if (m->body_jntnum[b] == 1 && m->jnt_type[first] == mjJNT_FREE) {
    // a free body's frame is its qpos; its joint has the world's z axis through the origin
    const mjtNum* q = d->qpos + m->jnt_qposadr[first];
    mju_copy3(pos, q);
    mju_copy4(quat, q + 3);
    mju_copy3(d->xanchor + 3 * first, pos);
    mjtNum* axis = d->xaxis + 3 * first;
    axis[0] = axis[1] = 0;
    axis[2] = 1;
  } else {
    // the fixed offset from the parent (the mocap pose for a mocap body)
    const int parent = m->body_parentid[b], mocap = m->body_mocapid[b];
    const mjtNum* offset = mocap >= 0 ? d->mocap_pos + 3 * mocap : m->body_pos + 3 * b;
    const mjtNum* turn = mocap >= 0 ? d->mocap_quat + 4 * mocap : m->body_quat + 4 * b;
    mjtNum rotated[3];
    mju_rotVecMat(rotated, offset, d->xmat + 9 * parent);
    mju_add3(pos, d->xpos + 3 * parent, rotated);
    mju_mulQuat(quat, d->xquat + 4 * parent, turn);
    // then each joint in turn, about its anchor
    for (int j = first; j < first + m->body_jntnum[b]; ++j) {
      const int adr = m->jnt_qposadr[j], type = m->jnt_type[j];
      mjtNum axis[3], anchor[3];
      mju_rotVecQuat(axis, m->jnt_axis + 3 * j, quat);
      mju_rotVecQuat(anchor, m->jnt_pos + 3 * j, quat);
      mju_addTo3(anchor, pos);
      if (type == mjJNT_SLIDE) {
        mju_addToScl3(pos, axis, d->qpos[adr] - m->qpos0[adr]);
      } else if (type == mjJNT_BALL || type == mjJNT_HINGE) {
        mjtNum local[4], turned[4];
        if (type == mjJNT_BALL) mju_copy4(local, d->qpos + adr);
        else mju_axisAngle2Quat(local, m->jnt_axis + 3 * j, d->qpos[adr] - m->qpos0[adr]);
        mju_mulQuat(turned, quat, local);
        mju_copy4(quat, turned);
        // keep the anchor where it was: the body turned about it, not about its origin
        mjtNum to_anchor[3], arm[3];
        mju_sub3(to_anchor, anchor, pos);
        mju_rotVecQuat(arm, m->jnt_pos + 3 * j, quat);
        for (int k = 0; k < 3; ++k) pos[k] += to_anchor[k] - arm[k];
      } else {
        mju_error_i("body_kinematics: a free joint that is not its body's only joint (%d)", j);
      }
      mju_copy3(d->xanchor + 3 * j, anchor);
      mju_copy3(d->xaxis + 3 * j, axis);
    }
  }
  mju_normalize4(quat);
  mju_copy4(d->xquat + 4 * b, quat);
  mju_copy3(d->xpos + 3 * b, pos);
  mju_quat2Mat(d->xmat + 9 * b, quat);
}

}  // namespace

void body_kinematics(const mjModel* m, mjData* d) {
  // the world
  mju_zero3(d->xpos);
  mju_unit4(d->xquat);
  mju_zero3(d->xipos);
  set_identity(d->xmat);
  set_identity(d->ximat);
  mj_normalizeQuat(m, d->qpos);
  for (int i = 0; i < m->nmocap; ++i) mju_normalize4(d->mocap_quat + 4 * i);
  // bodies come after their parents
  for (int b = 1; b < m->nbody; ++b) place_body(m, d, b);
  for (int b = 1; b < m->nbody; ++b)
    mj_local2Global(d, d->xipos + 3 * b, d->ximat + 9 * b, m->body_ipos + 3 * b, m->body_iquat + 4 * b, b,
                    m->body_sameframe[b]);
  for (int s = 0; s < m->nsite; ++s)
    mj_local2Global(d, d->site_xpos + 3 * s, d->site_xmat + 9 * s, m->site_pos + 3 * s, m->site_quat + 4 * s,
                    m->site_bodyid[s], m->site_sameframe[s]);
}

}  // namespace d2k
