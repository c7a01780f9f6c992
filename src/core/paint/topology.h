#pragma once
// What painting needs to know about a primitive's surface: vertices welded by position (UV and
// normal seams split one surface point into several vertices, which must keep one weight) and
// the neighbours of each welded point along triangle edges, for smoothing. Built once per
// primitive from its bind-space positions.
#include <cstdint>
#include <vector>

#include "core/model.h"

namespace skin::paint {

struct Topology {
  std::vector<uint32_t> weld;                   // vertex -> welded point
  std::vector<std::vector<uint32_t>> members;   // welded point -> its vertices
  std::vector<std::vector<uint32_t>> neighbours;  // welded point -> welded points sharing an edge
  size_t points() const { return members.size(); }
};

// `tolerance`: positions closer than this (model units) are one point.
Topology buildTopology(const Primitive& prim, float tolerance = 1e-6f);

// The welded points connected to `seed` through triangle edges (its mesh island).
std::vector<uint32_t> island(const Topology& topology, uint32_t seedPoint);

}  // namespace skin::paint
