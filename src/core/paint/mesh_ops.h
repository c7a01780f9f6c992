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
// then renormalised: what Blender's Smooth does for all groups. Across the seams between parts.
std::vector<VertexChange> smoothAll(const Parts& parts, const Topology& topology, int iterations,
                                    const Rules& rules);
// Sets `joint` to `value` on `points` (welded points; empty: every vertex of the parts).
std::vector<VertexChange> floodFill(const Parts& parts, const Topology& topology, const std::vector<uint32_t>& points,
                                    uint16_t joint, float value, const Rules& rules);

// Changes of several operations in a row on the same primitive, merged into one list (the first
// `before`, the last `after`).
void mergeChanges(std::vector<VertexChange>& into, const std::vector<VertexChange>& later);

// The same, dab after dab of a stroke, at a cost that follows each dab rather than the stroke
// so far: each vertex's place in the record is kept in an array indexed by vertex (grown to the
// largest vertex seen, and kept from stroke to stroke: clearing touches only the vertices the
// stroke changed), and changes that came back to where they started are dropped once, when the
// stroke is taken.
class StrokeChanges {
 public:
  void merge(std::vector<VertexChange>&& later);
  // Everything merged so far, no-ops included (undoing them is harmless).
  const std::vector<VertexChange>& all() const { return changes_; }
  // The net changes, in order of each vertex's first change; the record is left empty.
  std::vector<VertexChange> take();
  // Forgets everything merged (the index array stays allocated for the next stroke).
  void clear();

 private:
  std::vector<VertexChange> changes_;
  std::vector<uint32_t> at_;  // per vertex: 1 + its index in changes_, 0 when not there
};

}  // namespace skin::paint
