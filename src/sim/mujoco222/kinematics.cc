// The body pass of MuJoCo 2.2.2's mj_kinematics, its mj_comPos (engine_core_smooth.c) and
// mj_jac (engine_support.c). Every product below is written in the order MuJoCo's vector
// functions (engine_util_spatial.c, engine_util_blas.c) take, so that each result is the same
// double (tests/sim/kinematics_test.cc holds them equal bit for bit); inline, so a body costs
// its arithmetic rather than twenty library calls. One side of the MuJoCo version seam
// (src/sim/mujoco_seam.h); -DD2K_MUJOCO_FUNCTIONS=ON builds src/sim/mujoco_functions/ instead.
#include "d2k/sim/kinematics.h"

#include <Eigen/Core>
#include <cmath>

static_assert(mjVERSION_HEADER == 222, "these mirror MuJoCo 2.2.2's internals: configure with -DD2K_MUJOCO_FUNCTIONS=ON");

namespace d2k {
namespace {

// The passes below are compiled twice on x86-64, for AVX and for the baseline, and the loader
// picks the one the CPU has: AVX's three-operand forms save the register copies, about 15 % of
// the instructions. Both do the same IEEE operations in the same order (without FMA), so both
// give MuJoCo's doubles. A clone calls the baseline version of any helper it does not inline,
// hence always_inline on each.

[[gnu::always_inline]] inline bool is_unit_quat(const mjtNum* q) {
  return q[0] == 1 && q[1] == 0 && q[2] == 0 && q[3] == 0;
}

// res = R v (R row-major)
[[gnu::always_inline]] inline void rotate_by_mat(mjtNum* res, const mjtNum* R, const mjtNum* v) {
  const mjtNum x = R[0] * v[0] + R[1] * v[1] + R[2] * v[2];
  const mjtNum y = R[3] * v[0] + R[4] * v[1] + R[5] * v[2];
  const mjtNum z = R[6] * v[0] + R[7] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

// res = v turned by the unit quaternion q: v + 2 q_xyz x (q_w v + q_xyz x v)
[[gnu::always_inline]] inline void rotate_by_quat(mjtNum* res, const mjtNum* q, const mjtNum* v) {
  if (is_unit_quat(q)) {
    res[0] = v[0];
    res[1] = v[1];
    res[2] = v[2];
    return;
  }
  const mjtNum t0 = q[0] * v[0] + q[2] * v[2] - q[3] * v[1];
  const mjtNum t1 = q[0] * v[1] + q[3] * v[0] - q[1] * v[2];
  const mjtNum t2 = q[0] * v[2] + q[1] * v[1] - q[2] * v[0];
  res[0] = v[0] + 2 * (q[2] * t2 - q[3] * t1);
  res[1] = v[1] + 2 * (q[3] * t0 - q[1] * t2);
  res[2] = v[2] + 2 * (q[1] * t1 - q[2] * t0);
}

// res = a b (res may not be a or b)
[[gnu::always_inline]] inline void quat_product(mjtNum* res, const mjtNum* a, const mjtNum* b) {
  res[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
  res[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
  res[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
  res[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

// the row-major rotation matrix of the unit quaternion q
[[gnu::always_inline]] inline void quat_to_mat(mjtNum* R, const mjtNum* q) {
  if (is_unit_quat(q)) {
    for (int k = 0; k < 9; ++k) R[k] = k % 4 == 0;
    return;
  }
  const mjtNum ww = q[0] * q[0], wx = q[0] * q[1], wy = q[0] * q[2], wz = q[0] * q[3];
  const mjtNum xx = q[1] * q[1], xy = q[1] * q[2], xz = q[1] * q[3];
  const mjtNum yy = q[2] * q[2], yz = q[2] * q[3], zz = q[3] * q[3];
  R[0] = ww + xx - yy - zz;
  R[4] = ww - xx + yy - zz;
  R[8] = ww - xx - yy + zz;
  R[1] = 2 * (xy - wz);
  R[2] = 2 * (xz + wy);
  R[3] = 2 * (xy + wz);
  R[5] = 2 * (yz - wx);
  R[6] = 2 * (xz - wy);
  R[7] = 2 * (yz + wx);
}

// q scaled to unit length; the unit quaternion when it is (almost) zero
[[gnu::always_inline]] inline void normalize_quat(mjtNum* q) {
  const mjtNum norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (norm < mjMINVAL) {
    q[0] = 1;
    q[1] = q[2] = q[3] = 0;
    return;
  }
  const mjtNum inverse = 1 / norm;
  for (int k = 0; k < 4; ++k) q[k] *= inverse;
}

// the turn by angle about the unit axis
[[gnu::always_inline]] inline void axis_angle_quat(mjtNum* q, const mjtNum* axis, mjtNum angle) {
  if (angle == 0) {
    q[0] = 1;
    q[1] = q[2] = q[3] = 0;
    return;
  }
  const mjtNum s = std::sin(angle * 0.5);
  q[0] = std::cos(angle * 0.5);
  q[1] = axis[0] * s;
  q[2] = axis[1] * s;
  q[3] = axis[2] * s;
}

// a frame fixed in body b at (pos, quat), in the world (mj_local2Global): sameframe 1 is the
// body's frame, 2 its inertial frame
[[gnu::always_inline]] inline void place_in_body(const mjData* d, int b, mjtByte sameframe, const mjtNum* pos,
                                                 const mjtNum* quat, mjtNum* xpos, mjtNum* xmat) {
  if (sameframe == 0) {
    rotate_by_mat(xpos, d->xmat + 9 * b, pos);
    for (int k = 0; k < 3; ++k) xpos[k] += d->xpos[3 * b + k];
    mjtNum q[4];
    quat_product(q, d->xquat + 4 * b, quat);
    quat_to_mat(xmat, q);
    return;
  }
  const mjtNum* p = sameframe == 1 ? d->xpos + 3 * b : d->xipos + 3 * b;
  const mjtNum* R = sameframe == 1 ? d->xmat + 9 * b : d->ximat + 9 * b;
  for (int k = 0; k < 3; ++k) xpos[k] = p[k];
  for (int k = 0; k < 9; ++k) xmat[k] = R[k];
}

// res = a x b
[[gnu::always_inline]] inline void cross(mjtNum* res, const mjtNum* a, const mjtNum* b) {
  const mjtNum x = a[1] * b[2] - a[2] * b[1];
  const mjtNum y = a[2] * b[0] - a[0] * b[2];
  const mjtNum z = a[0] * b[1] - a[1] * b[0];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

// the inertia of a body of `mass` with principal moments `inertia` along the columns of R
// (its inertial frame), about a point `dif` behind its centre of mass: cinert's layout
// (3 diagonal, 3 off-diagonal moments, mass * dif, mass)
[[gnu::always_inline]] inline void inertia_at(mjtNum* res, const mjtNum* inertia, const mjtNum* R, const mjtNum* dif,
                                              mjtNum mass) {
  // R diag(inertia) R^T, from the rows of diag(inertia) R^T
  const mjtNum t[9] = {R[0] * inertia[0], R[3] * inertia[0], R[6] * inertia[0],
                       R[1] * inertia[1], R[4] * inertia[1], R[7] * inertia[1],
                       R[2] * inertia[2], R[5] * inertia[2], R[8] * inertia[2]};
  res[0] = R[0] * t[0] + R[1] * t[3] + R[2] * t[6];
  res[1] = R[3] * t[1] + R[4] * t[4] + R[5] * t[7];
  res[2] = R[6] * t[2] + R[7] * t[5] + R[8] * t[8];
  res[3] = R[0] * t[1] + R[1] * t[4] + R[2] * t[7];
  res[4] = R[0] * t[2] + R[1] * t[5] + R[2] * t[8];
  res[5] = R[3] * t[2] + R[4] * t[5] + R[5] * t[8];
  // the parallel-axis terms
  res[0] += mass * (dif[1] * dif[1] + dif[2] * dif[2]);
  res[1] += mass * (dif[0] * dif[0] + dif[2] * dif[2]);
  res[2] += mass * (dif[0] * dif[0] + dif[1] * dif[1]);
  res[3] -= mass * dif[0] * dif[1];
  res[4] -= mass * dif[0] * dif[2];
  res[5] -= mass * dif[1] * dif[2];
  for (int k = 0; k < 3; ++k) res[6 + k] = mass * dif[k];
  res[9] = mass;
}

// a rotation DOF about `axis` through a point `offset` from the centre it is expressed at:
// [axis; axis x offset]
[[gnu::always_inline]] inline void rotation_dof(mjtNum* res, const mjtNum* axis, const mjtNum* offset) {
  for (int k = 0; k < 3; ++k) res[k] = axis[k];
  cross(res + 3, axis, offset);
}

// the body frame (pos, quat) moved by joint j, whose axis and anchor it writes
[[gnu::always_inline]] inline void move_by_joint(const mjModel* m, mjData* d, int j, mjtNum* pos, mjtNum* quat) {
  const int adr = m->jnt_qposadr[j], type = m->jnt_type[j];
  mjtNum* axis = d->xaxis + 3 * j;
  mjtNum* anchor = d->xanchor + 3 * j;
  const mjtNum* at = m->jnt_pos + 3 * j;  // the anchor in the body frame
  // (most joints sit at their body's origin: turning a zero vector gives +0, and adding
  // +0 is all that is left of the sums below, -0 becoming +0 as it does in MuJoCo's)
  const bool centred = at[0] == 0 && at[1] == 0 && at[2] == 0;
  rotate_by_quat(axis, quat, m->jnt_axis + 3 * j);
  if (centred) {
    for (int k = 0; k < 3; ++k) anchor[k] = pos[k] + 0.0;
  } else {
    rotate_by_quat(anchor, quat, at);
    for (int k = 0; k < 3; ++k) anchor[k] += pos[k];
  }
  if (type == mjJNT_SLIDE) {
    const mjtNum shift = d->qpos[adr] - m->qpos0[adr];
    for (int k = 0; k < 3; ++k) pos[k] += axis[k] * shift;
  } else if (type == mjJNT_BALL || type == mjJNT_HINGE) {
    mjtNum local[4], turned[4];
    if (type == mjJNT_BALL) {
      for (int k = 0; k < 4; ++k) local[k] = d->qpos[adr + k];
    } else {
      axis_angle_quat(local, m->jnt_axis + 3 * j, d->qpos[adr] - m->qpos0[adr]);
    }
    quat_product(turned, quat, local);
    for (int k = 0; k < 4; ++k) quat[k] = turned[k];
    // keep the anchor where it was: the body turned about it, not about its origin
    if (centred) {
      for (int k = 0; k < 3; ++k) pos[k] += 0.0;
    } else {
      mjtNum arm[3];
      rotate_by_quat(arm, quat, at);
      for (int k = 0; k < 3; ++k) pos[k] += (anchor[k] - pos[k]) - arm[k];
    }
  } else {
    mju_error_i("body_kinematics: a free joint that is not its body's only joint (%d)", j);
  }
}

// the frame of body b from its parent's frame and its joints
[[gnu::always_inline]] inline void place_body(const mjModel* m, mjData* d, int b) {
  mjtNum pos[3], quat[4];
  const int first = m->body_jntadr[b];
  if (m->body_jntnum[b] == 1 && m->jnt_type[first] == mjJNT_FREE) {
    // a free body's frame is its qpos; its joint has the world's z axis through the origin
    const mjtNum* q = d->qpos + m->jnt_qposadr[first];
    for (int k = 0; k < 3; ++k) pos[k] = d->xanchor[3 * first + k] = q[k];
    for (int k = 0; k < 4; ++k) quat[k] = q[3 + k];
    mjtNum* axis = d->xaxis + 3 * first;
    axis[0] = axis[1] = 0;
    axis[2] = 1;
  } else {
    // the fixed offset from the parent (the mocap pose for a mocap body)
    const int parent = m->body_parentid[b], mocap = m->body_mocapid[b];
    const mjtNum* offset = mocap >= 0 ? d->mocap_pos + 3 * mocap : m->body_pos + 3 * b;
    const mjtNum* turn = mocap >= 0 ? d->mocap_quat + 4 * mocap : m->body_quat + 4 * b;
    rotate_by_mat(pos, d->xmat + 9 * parent, offset);
    for (int k = 0; k < 3; ++k) pos[k] += d->xpos[3 * parent + k];
    quat_product(quat, d->xquat + 4 * parent, turn);
    // then each joint in turn, about its anchor
    for (int j = first; j < first + m->body_jntnum[b]; ++j) move_by_joint(m, d, j, pos, quat);
  }
  normalize_quat(quat);
  for (int k = 0; k < 4; ++k) d->xquat[4 * b + k] = quat[k];
  for (int k = 0; k < 3; ++k) d->xpos[3 * b + k] = pos[k];
  quat_to_mat(d->xmat + 9 * b, quat);
}

}  // namespace

#if defined(__x86_64__)
__attribute__((target_clones("avx", "default")))
#endif
void body_kinematics(const mjModel* m, mjData* d) {
  // the world
  mju_zero3(d->xpos);
  mju_unit4(d->xquat);
  mju_zero3(d->xipos);
  quat_to_mat(d->xmat, d->xquat);
  quat_to_mat(d->ximat, d->xquat);
  mj_normalizeQuat(m, d->qpos);
  for (int i = 0; i < m->nmocap; ++i) normalize_quat(d->mocap_quat + 4 * i);
  // bodies come after their parents
  for (int b = 1; b < m->nbody; ++b) place_body(m, d, b);
  for (int b = 1; b < m->nbody; ++b)
    place_in_body(d, b, m->body_sameframe[b], m->body_ipos + 3 * b, m->body_iquat + 4 * b, d->xipos + 3 * b,
                  d->ximat + 9 * b);
  for (int s = 0; s < m->nsite; ++s)
    place_in_body(d, m->site_bodyid[s], m->site_sameframe[s], m->site_pos + 3 * s, m->site_quat + 4 * s,
                  d->site_xpos + 3 * s, d->site_xmat + 9 * s);
}

namespace {

// subtree_com: children before parents, mass-weighted sums of centres, each handed on before
// it becomes a centre. x and y are added as a pair, z alone, everywhere: a pair loaded from two
// scalar stores stalls on store forwarding, every body.
[[gnu::always_inline]] inline void subtree_centres(const mjModel* m, mjData* d) {
  const int nbody = m->nbody;
  mjMARKSTACK;
  mjtNum* mass = mj_stackAlloc(d, nbody);  // of each subtree (kg)
  for (int b = 0; b < nbody; ++b) mass[b] = 0;
  for (int k = 0; k < 3 * nbody; ++k) d->subtree_com[k] = 0;
  for (int b = nbody - 1; b >= 0; --b) {
    mjtNum* com = d->subtree_com + 3 * b;
    const mjtNum* at = d->xipos + 3 * b;
    const mjtNum own = m->body_mass[b];
    Eigen::Map<Eigen::Array2d>(com) += Eigen::Map<const Eigen::Array2d>(at) * own;
    com[2] += at[2] * own;
    mass[b] += own;
    if (b > 0) {
      const int parent = m->body_parentid[b];
      mjtNum* up = d->subtree_com + 3 * parent;
      Eigen::Map<Eigen::Array2d>(up) += Eigen::Map<const Eigen::Array2d>(com);
      up[2] += com[2];
      mass[parent] += mass[b];
    }
    if (mass[b] < mjMINVAL) {
      for (int k = 0; k < 3; ++k) com[k] = at[k];
    } else {
      const mjtNum inverse = 1.0 / mjMAX(mjMINVAL, mass[b]);
      Eigen::Map<Eigen::Array2d>(com) *= inverse;
      com[2] *= inverse;
    }
  }
  mjFREESTACK;
}

// cdof of joint j: its motion DOFs at the centre of its root's subtree
[[gnu::always_inline]] inline void motion_dofs(const mjModel* m, mjData* d, int j) {
  mjtNum* dof = d->cdof + 6 * m->jnt_dofadr[j];
  const int body = m->jnt_bodyid[j];
  const mjtNum* root = d->subtree_com + 3 * m->body_rootid[body];
  const mjtNum* anchor = d->xanchor + 3 * j;
  const mjtNum offset[3] = {root[0] - anchor[0], root[1] - anchor[1], root[2] - anchor[2]};
  switch (m->jnt_type[j]) {
    case mjJNT_FREE:
      // three world translations, then three turns as for a ball
      for (int k = 0; k < 18; ++k) dof[k] = 0;
      for (int k = 0; k < 3; ++k) dof[3 + 7 * k] = 1;
      dof += 18;
      [[fallthrough]];
    case mjJNT_BALL:
      // about the body's own axes (the columns of its frame)
      for (int k = 0; k < 3; ++k) {
        const mjtNum* R = d->xmat + 9 * body;
        const mjtNum axis[3] = {R[k], R[k + 3], R[k + 6]};
        rotation_dof(dof + 6 * k, axis, offset);
      }
      break;
    case mjJNT_SLIDE:
      for (int k = 0; k < 3; ++k) {
        dof[k] = 0;
        dof[3 + k] = d->xaxis[3 * j + k];
      }
      break;
    case mjJNT_HINGE:
      rotation_dof(dof, d->xaxis + 3 * j, offset);
      break;
  }
}

}  // namespace

#if defined(__x86_64__)
__attribute__((target_clones("avx", "default")))
#endif
void com_positions(const mjModel* m, mjData* d) {
  subtree_centres(m, d);
  for (int b = 1; b < m->nbody; ++b) {
    const mjtNum* root = d->subtree_com + 3 * m->body_rootid[b];
    const mjtNum* at = d->xipos + 3 * b;
    const mjtNum dif[3] = {at[0] - root[0], at[1] - root[1], at[2] - root[2]};
    inertia_at(d->cinert + 10 * b, m->body_inertia + 3 * b, d->ximat + 9 * b, dif, m->body_mass[b]);
  }
  for (int j = 0; j < m->njnt; ++j) motion_dofs(m, d, j);
}

void site_jacobian(const mjModel* m, const mjData* d, int site, mjtNum* jac, int ld) {
  for (int j = 0; j < m->nv; ++j) {
    for (int r = 0; r < 6; ++r) jac[r + j * ld] = 0;
  }
  int body = m->site_bodyid[site];
  const mjtNum* point = d->site_xpos + 3 * site;
  const mjtNum* root = d->subtree_com + 3 * m->body_rootid[body];
  const mjtNum offset[3] = {point[0] - root[0], point[1] - root[1], point[2] - root[2]};
  // the DOFs that move the site: the nearest body with some, then their ancestors
  while (body > 0 && m->body_dofnum[body] == 0) body = m->body_parentid[body];
  if (body == 0) return;
  for (int j = m->body_dofadr[body] + m->body_dofnum[body] - 1; j >= 0; j = m->dof_parentid[j]) {
    const mjtNum* dof = d->cdof + 6 * j;
    mjtNum* col = jac + j * ld;
    mjtNum turn[3];
    cross(turn, dof, offset);
    for (int k = 0; k < 3; ++k) {
      col[k] = dof[3 + k] + turn[k];
      col[3 + k] = dof[k];
    }
  }
}

}  // namespace d2k
