// The model patch on MuJoCo's own functions (-DD2K_MUJOCO_FUNCTIONS=ON, docs/mujoco.md): the
// patch mirrors MuJoCo 2.2.2's compiler (src/mjcf/mujoco222/model_patch.cc), so here every
// text is compiled. A text is its own skeleton, with no number to patch.
#include "d2k/mjcf/model_patch.h"

namespace d2k {

MjcfNumbers read_mjcf_numbers(const std::string& mjcf) {
  MjcfNumbers n;
  n.skeleton = mjcf;
  n.finite = false;
  return n;
}

mjModel* patch_model(const mjModel*, const MjcfNumbers&) { return nullptr; }

bool model_patching() { return false; }

}  // namespace d2k
