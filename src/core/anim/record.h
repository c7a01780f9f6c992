#pragma once
// Keys of the whole rig at once (Shift+K), and the JSON pose sequence File > Export Keys writes.
#include <string>
#include <vector>

#include "core/anim/keys.h"
#include "core/model.h"
#include "core/rig/pose.h"

namespace skin {

// Every joint of every skin, ascending (the joints a rig-wide key covers).
std::vector<int> skinJoints(const Model& model);

// Keys every skin joint's channels in `mask` at `time` (adding or replacing keys; channels the
// clip lacks are created with `interpolation`).
void setKey(const Model& model, const Pose& pose, float time, Animation& clip, ChannelMask mask = {},
            Interpolation interpolation = Interpolation::Linear);

// The clip at each of its key times as a JSON pose sequence:
// {"skinlabPoseSequence": 1, "name": ..., "keys": [{"time": t, "joints": {name: TRS}}]}.
std::string keysToJson(const Model& model, const Animation& clip);

}  // namespace skin
