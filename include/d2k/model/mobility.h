// How many independent directions a tool can move in: the generic rank of its Jacobian.
#pragma once

#include "d2k/model/mechanism.h"

namespace d2k {

// joint vectors tool_mobility tries; the rank at a random draw is the generic rank with
// probability 1, the extra draws guard against a near-singular one
constexpr int kMobilitySamples = 3;

// the rank of the 6 x n Jacobian of the tool's control point (3 translations, 3 rotations)
// over the joints between it and the world, at generic joint positions: the largest rank at
// kMobilitySamples joint vectors drawn within the joint limits (unlimited hinges over a full
// turn) from a fixed sequence, so the same mechanism always gets the same answer. A chain of
// roll joints on one axis has mobility 1 however many joints it has; a stretched arm that is
// singular at zero is counted at the drawn positions. include_base: the base module's joints
// count too (a free base alone gives 6)
int tool_mobility(const Mechanism& mech, const EndEffector& tool, bool include_base);

}  // namespace d2k
