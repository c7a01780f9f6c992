#pragma once
// X-mirror painting: joints pair by name (Left/Right, left/right, L/R and .L/.R, _L/_R, _l/_r,
// -L/-R at either end), and welded points pair by their bind-space position reflected across
// a plane through the origin (x = 0 by default, as Blender's X-mirror).
#include <cstdint>
#include <string>
#include <vector>

#include "core/model.h"
#include "core/paint/topology.h"

namespace skin::paint {

// The name of the other side ("" when the name has no side).
std::string mirroredName(const std::string& name);

// Per joint of the skin, the joint (index into skin.joints) on the other side; a joint without
// a pair (the spine) mirrors to itself.
std::vector<uint16_t> mirrorJoints(const Model& model, const Skin& skin);

constexpr uint32_t kNoMirror = 0xFFFFFFFFu;
// Per welded point, the point at the mirrored position (within `tolerance`), else kNoMirror.
std::vector<uint32_t> mirrorPoints(const Primitive& prim, const Topology& topology, int axis, float tolerance);

}  // namespace skin::paint
