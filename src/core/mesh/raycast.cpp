#include "core/mesh/raycast.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/bounds.h"
#include "core/mesh/ray_triangle.h"

namespace skin {
namespace {

bool hitsBox(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& o, const glm::vec3& inv, float best) {
  float t0 = 0.0f, t1 = best;
  for (int a = 0; a < 3; ++a) {
    float n = (lo[a] - o[a]) * inv[a], f = (hi[a] - o[a]) * inv[a];
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return false;
  }
  return true;
}

// The hit on triangle `first` (its first index) at distance t and barycentrics (u, v).
RayHit hitOn(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& tri, int part, uint32_t first, float t,
             float u, float v, const glm::vec3& origin, const glm::vec3& dir) {
  RayHit h;
  h.hit = true;
  h.part = part;
  h.triangle = first;
  h.distance = t;
  h.point = origin + dir * t;
  const glm::vec3 a = pos[tri[first]];
  glm::vec3 n = glm::cross(pos[tri[first + 1]] - a, pos[tri[first + 2]] - a);
  const float len = glm::length(n);
  n = len > 0 ? n / len : -dir;
  h.normal = glm::dot(n, dir) > 0 ? -n : n;
  const float w = 1.0f - u - v;
  h.nearestVertex = w >= u && w >= v ? tri[first] : u >= v ? tri[first + 1] : tri[first + 2];
  return h;
}

}  // namespace

RayHit raycast(const std::vector<RayPart>& parts, const glm::vec3& origin, const glm::vec3& dir) {
  RayHit best;
  float bestT = 1e30f;
  const glm::vec3 inv(1.0f / (std::abs(dir.x) > 1e-12f ? dir.x : 1e-12f), 1.0f / (std::abs(dir.y) > 1e-12f ? dir.y : 1e-12f),
                      1.0f / (std::abs(dir.z) > 1e-12f ? dir.z : 1e-12f));
  for (size_t p = 0; p < parts.size(); ++p) {
    const auto& pos = *parts[p].positions;
    const auto& tri = *parts[p].triangles;
    if (pos.empty() || tri.empty()) continue;
    if (parts[p].bvh) {
      // The tree's root box stands for the part's box, which would cost a pass over its vertices.
      const TriangleBvh::RayHit h = parts[p].bvh->raycast(pos, origin, dir, bestT);
      if (h.hit && h.t < bestT) {
        bestT = h.t;
        best = hitOn(pos, tri, static_cast<int>(p), 3 * h.triangle, h.t, h.u, h.v, origin, dir);
      }
      continue;
    }
    const Bounds box = boundsOf(pos);
    if (!hitsBox(box.min, box.max, origin, inv, bestT)) continue;
    for (size_t i = 0; i + 2 < tri.size(); i += 3) {
      // Both faces: open meshes show their inside.
      float t = 0, u = 0, v = 0;
      if (!rayMeetsTriangle(origin, dir, pos[tri[i]], pos[tri[i + 1]], pos[tri[i + 2]], 1e-14f, t, u, v)) continue;
      if (t <= 0.0f || t >= bestT) continue;
      bestT = t;
      best = hitOn(pos, tri, static_cast<int>(p), static_cast<uint32_t>(i), t, u, v, origin, dir);
    }
  }
  return best;
}

}  // namespace skin
