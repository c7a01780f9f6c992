#pragma once
// The changes that put computed weights (automatic weights: envelope, bone heat, BBW) on a
// primitive, as one undo step: for every joint, or only for one joint (the others scale under
// the rules), with locked joints keeping theirs and the computed ones sharing what is left.
// Pure, so that the automatic-weights job can make them on its own thread from its copy of the
// primitive: at 1M vertices this is a quarter of a second that the UI thread no longer spends.
#include <vector>

#include "core/paint/brush.h"

namespace skin::paint {

struct ComputedWeightsOptions {
  bool selectedOnly = false;  // only `joint`'s weight is taken from the computed ones
  uint16_t joint = 0;
  Rules rules;                // locked joints, auto-normalize
};

// `rows`: the computed influences per vertex (prim.vertexCount() of them). Vertices whose
// influences do not change are left out.
std::vector<VertexChange> computedWeightChanges(const Primitive& prim, const std::vector<Influences>& rows,
                                                const ComputedWeightsOptions& options);

}  // namespace skin::paint
