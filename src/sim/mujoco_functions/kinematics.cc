// body_kinematics, com_positions and site_jacobian by MuJoCo's own functions: the side of the
// MuJoCo version seam (src/sim/mujoco_seam.h) for a MuJoCo other than 2.2.2, built with
// -DD2K_MUJOCO_FUNCTIONS=ON. mj_kinematics places the geoms too, which the mirror leaves out.
#include <vector>

#include "d2k/sim/kinematics.h"

namespace d2k {

void body_kinematics(const mjModel* m, mjData* d) { mj_kinematics(m, d); }

void com_positions(const mjModel* m, mjData* d) { mj_comPos(m, d); }

void site_jacobian(const mjModel* m, const mjData* d, int site, mjtNum* jac, int ld) {
  // mj_jacSite writes 3 x nv row-major blocks; the seam's layout is a 6 x nv column-major one
  thread_local std::vector<mjtNum> jacp, jacr;  // grown once per thread, not per step
  jacp.resize(3 * static_cast<size_t>(m->nv));
  jacr.resize(3 * static_cast<size_t>(m->nv));
  mj_jacSite(m, d, jacp.data(), jacr.data(), site);
  for (int j = 0; j < m->nv; ++j) {
    for (int k = 0; k < 3; ++k) {
      jac[j * ld + k] = jacp[k * m->nv + j];
      jac[j * ld + 3 + k] = jacr[k * m->nv + j];
    }
  }
}

}  // namespace d2k
