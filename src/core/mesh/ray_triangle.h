#pragma once
// Where a ray meets a triangle (Möller-Trumbore, either face): the one test picking, the
// triangle tree and bone heat's visibility share, so that the tree and the brute force it is
// checked against agree to the bit.
#include <cmath>

#include <glm/glm.hpp>

namespace skin {

// True when origin + t dir (any t) meets triangle (a, b, c) at barycentrics (u, v); false when
// it misses or the triangle is edge-on to the ray (|det| < minDet).
inline bool rayMeetsTriangle(const glm::vec3& origin, const glm::vec3& dir, const glm::vec3& a, const glm::vec3& b,
                             const glm::vec3& c, float minDet, float& t, float& u, float& v) {
  const glm::vec3 e1 = b - a, e2 = c - a, pv = glm::cross(dir, e2);
  const float det = glm::dot(e1, pv);
  if (std::abs(det) < minDet) return false;
  const float invDet = 1.0f / det;
  const glm::vec3 tv = origin - a;
  u = glm::dot(tv, pv) * invDet;
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 qv = glm::cross(tv, e1);
  v = glm::dot(dir, qv) * invDet;
  if (v < 0.0f || u + v > 1.0f) return false;
  t = glm::dot(e2, qv) * invDet;
  return true;
}

}  // namespace skin
