#pragma once
// Re-skinning a few vertices of a deformed draw after their weights changed: what a brush dab
// needs, at a cost that follows the dab rather than the mesh. Exact for the methods whose
// kernel reads only the vertex itself (LBS, DQS: no precomputation, no whole-mesh pass); the
// others, and a primitive whose morph targets are active, need the whole draw again.
#include <cstdint>
#include <vector>

#include "core/skinning/skin_model.h"

namespace skin {

// True when redeformVertices can serve `method` on this draw at this pose.
bool canRedeformVertices(const Model& model, const SkinnedDraw& draw, const Pose& pose, Method method);

// Skins `vertices` of draws[draw] again into `out` (the draw deformed at `pose` by deformDraws
// with the same options), leaving every other vertex as it is. The kernels work on each vertex
// alone, so the result is what deformDraws gives for them. False (and `out` untouched) when
// canRedeformVertices says no.
bool redeformVertices(const Model& model, const std::vector<SkinnedDraw>& draws, size_t draw, const Pose& pose,
                      const DeformOptions& options, const std::vector<uint32_t>& vertices, DeformedPrimitive& out);

// After `vertices` of primitive (mesh, primitive) changed their weights: each draw of it keeps
// its resolved joints (kFollowRoot as the skin's root slot, see SkinnedDraw) right by those
// rows alone, what skinnedDraws would give for them; a draw that had none to resolve and now
// has, or whose slot count changed, is resolved anew.
void updateDrawJoints(const Model& model, std::vector<SkinnedDraw>& draws, int mesh, int primitive,
                      const std::vector<uint32_t>& vertices);

}  // namespace skin
