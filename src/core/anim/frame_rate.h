#pragma once
// The frame rate a clip was keyed at. glTF stores times in seconds and no rate, but exporters
// key on a frame grid (Blender 24, Mixamo 30, motion capture 60 or 120): the timeline numbers
// frames when every key time lies on one.
#include <optional>

#include "core/model.h"

namespace skin {

// The lowest of the common rates (24, 25, 30, 48, 50, 60, 100, 120) whose frame grid holds
// every key time of the clip within 2% of a frame; nullopt when none does (keys placed freely,
// or all at one time).
std::optional<float> keyedFrameRate(const Animation& clip);

}  // namespace skin
