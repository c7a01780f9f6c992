#pragma once
// Which surface the cursor is over: the nearest triangle a ray hits among posed primitives,
// with the hit point, the triangle's normal and the hit triangle's nearest vertex. The nearest
// hit is the one the viewer sees (what a depth test keeps), so painting never reaches through
// to the far side.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/triangle_bvh.h"

namespace skin {

struct RayHit {
  bool hit = false;
  int part = -1;            // index into the parts given
  uint32_t triangle = 0;    // first index of the triangle in the part's index list
  float distance = 0;       // along the (unit) ray direction
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f};   // unit, facing the ray's origin
  uint32_t nearestVertex = 0;
};

struct RayPart {
  const std::vector<glm::vec3>* positions = nullptr;  // posed, world space
  const std::vector<uint32_t>* triangles = nullptr;   // triangle list
  // Built over `triangles` and refitted to `positions`: the part is searched through it, in
  // time that grows with the log of its triangles. Null: every triangle is tested (the
  // reference the tree is checked against).
  const TriangleBvh* bvh = nullptr;
};

RayHit raycast(const std::vector<RayPart>& parts, const glm::vec3& origin, const glm::vec3& direction);

}  // namespace skin
