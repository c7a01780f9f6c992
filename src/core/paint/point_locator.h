#pragma once
// Finding a primitive's welded points near a place in time that follows what is found, not the
// mesh: the triangle tree over its posed surface (core/mesh/triangle_bvh.h), the few points on
// no triangle (which the tree cannot hold, tested one by one), and marks that tell a point seen
// twice in one search, kept between searches so that no search clears a mesh-sized array.
#include <cstdint>
#include <vector>

#include "core/mesh/triangle_bvh.h"
#include "core/paint/topology.h"

namespace skin::paint {

class VisitMarks {
 public:
  // A new search over `points` points: nothing is marked.
  void begin(size_t points);
  // True the first time `point` is marked in this search.
  bool mark(uint32_t point) {
    if (stamp_[point] == epoch_) return false;
    stamp_[point] = epoch_;
    return true;
  }

 private:
  std::vector<uint32_t> stamp_;
  uint32_t epoch_ = 0;
};

// Points whose first vertex (the one footprints measure) is on no triangle of `indices` (in the
// topology's numbering: across the parts when it welds several).
std::vector<uint32_t> loosePoints(const Topology& topology, const std::vector<uint32_t>& indices);

struct PointLocator {
  // The tree over each part's triangles (core/paint/parts.h), fitted to its posed positions,
  // and the number of the part's first vertex across the parts (0 for a single primitive).
  struct Tree {
    const TriangleBvh* bvh = nullptr;
    uint32_t first = 0;
  };
  std::vector<Tree> trees;
  const std::vector<uint32_t>* loose = nullptr;     // loosePoints() of the same surface
  VisitMarks* marks = nullptr;                      // scratch, any size
};

}  // namespace skin::paint
