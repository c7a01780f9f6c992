#pragma once
// Whole-mesh weight operations (each becomes one undo step in the viewer and runs headless in
// `skinlab weights`): normalize, prune small weights, limit influences, smooth, flood fill.
// Each returns only the vertices it changes.
#include <vector>

#include "core/paint/brush.h"

namespace skin::paint {

std::vector<VertexChange> normalizeAll(const Primitive& prim, const Rules& rules);
std::vector<VertexChange> pruneAll(const Primitive& prim, float threshold, const Rules& rules);
std::vector<VertexChange> limitAll(const Primitive& prim, int maxInfluences, const Rules& rules);
// Every joint's weight averaged with the neighbours', `iterations` times (factor 0.5 each),
// then renormalised: what Blender's Smooth does for all groups.
std::vector<VertexChange> smoothAll(const Primitive& prim, const Topology& topology, int iterations,
                                    const Rules& rules);
// Sets `joint` to `value` on `points` (welded points; empty: the whole primitive).
std::vector<VertexChange> floodFill(const Primitive& prim, const Topology& topology, const std::vector<uint32_t>& points,
                                    uint16_t joint, float value, const Rules& rules);

// Changes of several operations in a row on the same primitive, merged into one list (the first
// `before`, the last `after`).
void mergeChanges(std::vector<VertexChange>& into, const std::vector<VertexChange>& later);

}  // namespace skin::paint
