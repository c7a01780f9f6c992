#pragma once
// The surface a solve runs on (bone heat, BBW, later delta mush): the primitive's welded points
// and the triangles between them, with the degenerate ones left out. A triangle with two corners
// welded together or (almost) no area has no cotangents worth the name, and one such sliver
// would dominate the Laplacian, so it is dropped here once and counted for the notes.
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/topology.h"
#include "core/model.h"

namespace skin {

struct WeldedSurface {
  Topology topology;                  // welded at weldTolerance of the primitive's size
  std::vector<glm::vec3> points;      // per welded point: the position of its first vertex
  std::vector<glm::uvec3> triangles;  // over welded points, in the primitive's order; none degenerate
  size_t degenerate = 0;              // triangles left out
  float size = 0;                     // the bounding diagonal (at least 1e-9): the scale tolerances follow
};

WeldedSurface weldSurface(const Primitive& prim);

// True when the triangle over `points` cannot carry a Laplacian: a repeated corner, or an area of
// at most 1e-12 size^2 (or not a number).
bool degenerateTriangle(const std::vector<glm::vec3>& points, const glm::uvec3& t, float size);

}  // namespace skin
