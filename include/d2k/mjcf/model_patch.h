// A compiled model reused for another design of the same topology: MuJoCo 2.2.2 compiles XML
// under one global mutex (0.3-1.1 ms), while most children of parameter mutation and crossover
// differ from a model already compiled only in numbers. Those are written into a copy of it,
// and what MuJoCo's compiler derives from them is derived again, to the same doubles.
//
// "Same topology" is exact and mechanical: two MJCF texts whose skeletons are equal, the
// skeleton being the text with the value of every patchable attribute (the list in
// model_patch.cc: body, inertial, joint, geom and site poses and sizes, masses, inertias,
// joint ranges, damping and armature, actuator gears, ranges and gains, keyframes) replaced by
// its count of numbers. Everything else, names, element order, types, flags, meshes, options,
// sizes, is in the skeleton and so equal.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

namespace d2k {

// where one patchable attribute's numbers go
enum class PatchField : std::uint8_t {
  BodyPos, BodyQuat,                           // <body pos quat>
  InertialPos, InertialMass, InertialFull,     // <inertial pos mass fullinertia>
  JointPos, JointAxis, JointRange, JointDamping, JointArmature,
  GeomSize, GeomPos, GeomQuat,                 // primitive geoms only (a mesh's frame is MuJoCo's)
  SitePos, SiteQuat,
  ActuatorGear, ActuatorCtrlRange, ActuatorForceRange, ActuatorGainPrm, ActuatorBiasPrm,
  KeyTime, KeyQpos, KeyQvel, KeyCtrl,
};

// one patchable attribute of the text
struct PatchValue {
  PatchField field;
  int body = 0;   // the MuJoCo body it belongs to (body-tree fields), else -1
  int index = 0;  // the joint, geom or site among its body's; the actuator's or key's id
  std::uint32_t first = 0, count = 0;  // its numbers in MjcfNumbers::numbers
};

// an MJCF text taken apart into its skeleton and the numbers of its patchable attributes
struct MjcfNumbers {
  std::string skeleton;
  std::vector<PatchValue> values;  // in text order
  std::vector<double> numbers;
  std::vector<char> explicit_inertial;  // per MuJoCo body: has an <inertial> element
  std::vector<char> key_has_qpos;       // per key: writes qpos (else it is qpos0)
  bool finite = true;                   // every patchable number read and finite
};

// splits MJCF text (as d2k's writer prints it: double-quoted attributes) into skeleton and
// numbers. Never throws on odd text: what it does not recognise stays in the skeleton.
MjcfNumbers read_mjcf_numbers(const std::string& mjcf);

// a copy of base, which was compiled from a text with numbers' skeleton, holding the model
// MuJoCo's compiler makes from numbers' text: every patchable field written, every field the
// compiler derives from them derived again (frames, principal inertia, bounding radii,
// simple-body flags, qpos0 of free joints, keyframes, then mj_setConst for subtree masses,
// invweights, dof_M0, actuator length0 / acc0 and the statistics). Null when some number
// would make the compiler refuse the text or is not finite: compile that text instead.
// The caller frees the model with mj_deleteModel.
// @throws MujocoError if MuJoCo fails to allocate
mjModel* patch_model(const mjModel* base, const MjcfNumbers& numbers);

// whether this build patches: the patch mirrors MuJoCo 2.2.2's compiler (src/mjcf/mujoco222/),
// and a build on MuJoCo's own functions (-DD2K_MUJOCO_FUNCTIONS=ON, docs/mujoco.md) compiles
// every text instead (patch_model gives null there)
bool model_patching();

}  // namespace d2k
