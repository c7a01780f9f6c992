#pragma once
// A primitive's surface as points and edges: vertices welded by position (UV and normal seams
// split one surface point into several vertices, which must move and weigh as one) and the
// neighbours of each welded point along triangle edges. Painting, smoothing, bone heat and BBW
// all work on this one topology, welded at one tolerance, so that they agree on what a point is.
#include <cstdint>
#include <vector>

#include "core/model.h"

namespace skin {

struct Topology {
  std::vector<uint32_t> weld;                     // vertex -> welded point
  std::vector<std::vector<uint32_t>> members;     // welded point -> its vertices, ascending
  std::vector<std::vector<uint32_t>> neighbours;  // welded point -> welded points sharing an edge, ascending
  size_t points() const { return members.size(); }
};

// `tolerance`: positions closer than this (model units) are one point.
Topology buildTopology(const Primitive& prim, float tolerance = 1e-6f);

// The weld tolerance for a mesh whose bounding diagonal is `size`: a millionth of it (seams are
// exact copies, but files round them differently), never below 1e-9 so that a tiny or
// point-like mesh still welds its exact duplicates.
float weldTolerance(float size);

// buildTopology at weldTolerance of the primitive's own bounding diagonal: what every tool uses.
Topology weldTopology(const Primitive& prim);

// The welded points connected to `seedPoint` through triangle edges (its mesh island), ascending.
std::vector<uint32_t> island(const Topology& topology, uint32_t seedPoint);

}  // namespace skin
