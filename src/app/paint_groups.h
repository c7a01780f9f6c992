#pragma once
// The surfaces the brush paints: the skinned draws of one node (its mesh's primitives, under
// one skin) are one surface (core/paint/parts.h), so that a stroke, a smooth, a fill or a
// selection crosses the seam between a body and a glove the exporter made a primitive of its
// own, as it crosses a UV seam inside one primitive.
#include <cstddef>
#include <utility>
#include <vector>

#include "core/model.h"
#include "core/paint/parts.h"
#include "core/skinning/skin_model.h"

namespace skin::app {

using PrimitiveKey = std::pair<int, int>;  // mesh, primitive

inline PrimitiveKey primitiveKey(const Model& model, const SkinnedDraw& draw) {
  return {model.nodes[draw.node].mesh, draw.primitive};
}

struct PaintGroup {
  int node = -1;
  std::vector<size_t> draws;          // indices into the draws, ascending
  std::vector<PrimitiveKey> keys;     // each draw's primitive: a surface's identity (two nodes drawing one mesh share it)
};

// The groups of `draws`, in the order of their first draw; every draw is in exactly one.
std::vector<PaintGroup> paintGroups(const Model& model, const std::vector<SkinnedDraw>& draws);
// The group's primitives as one surface, numbered in draw order.
paint::Parts partsOf(const Model& model, const PaintGroup& group);
// Where `draw` is among the group's parts, -1 when it is not one of them.
int partOf(const PaintGroup& group, size_t draw);
// The group's triangles (per draw, in each part's numbering) in the parts' numbering.
std::vector<uint32_t> joinTriangles(const PaintGroup& group, const std::vector<std::vector<uint32_t>>& perDraw,
                                    const paint::Parts& parts);

}  // namespace skin::app
