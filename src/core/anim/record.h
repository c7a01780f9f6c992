#pragma once
// Setting keys: the current pose of every joint recorded at a time into an animation the user
// builds, exported as glTF-ready samplers (LINEAR, one channel per joint and path).
#include <string>

#include "core/model.h"
#include "core/rig/pose.h"

namespace skin {

// Adds (or replaces, at an existing time within 1e-4 s) a key of every skin joint's translation,
// rotation and scale at `time`. The animation's channels are created on first use.
void setKey(const Model& model, const Pose& pose, float time, Animation& animation);

// The recorded keys as a JSON pose sequence: {"keys": [{"time": t, "joints": {name: TRS}}]}.
std::string keysToJson(const Model& model, const Animation& animation);

}  // namespace skin
