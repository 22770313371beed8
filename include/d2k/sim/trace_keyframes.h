// A recorded trajectory (d2k eval --record) as MJCF keyframes, so that MuJoCo's own tools
// (simulate's key slider, mj_resetDataKeyframe) replay it on the exported model.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "d2k/mjcf/writer.h"
#include "d2k/sim/trace.h"

namespace d2k {

// one keyframe per row of the trace, or per row at least `interval` s after the last one kept
// (the first and the last row always): qpos and qvel from its q: and v: columns, ctrl for
// the model's actuators: the actuated joint's position for position servos, the recorded
// effort (f:<actuator>) for torque motors. Keys are named "trace<row>", row from 1.
// m: the model compiled from the MJCF the keys go into (without them), to map joints to qpos.
// @throws InputError naming file:line:col for a joint or actuator of the model the trace has
//   no column for, a q: column naming no joint of the model, or a trace without rows
std::vector<MjcfKeyframe> trace_keyframes(const Trace& trace, const mjModel* m, MjcfActuators actuators,
                                          double interval, const std::string& file);

}  // namespace d2k
