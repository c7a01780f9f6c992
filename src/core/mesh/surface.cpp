#include "core/mesh/surface.h"

#include <algorithm>

#include "core/mesh/bounds.h"

namespace skin {

bool degenerateTriangle(const std::vector<glm::vec3>& pts, const glm::uvec3& t, float size) {
  if (t.x == t.y || t.y == t.z || t.x == t.z) return true;
  const float area = 0.5f * glm::length(glm::cross(pts[t.y] - pts[t.x], pts[t.z] - pts[t.x]));
  return !(area > 1e-12 * size * size);
}

WeldedSurface weldSurface(const Primitive& prim) {
  WeldedSurface s;
  const float diagonal = boundsOf(prim.positions).diagonal();
  s.size = std::max(diagonal, 1e-9f);
  s.topology = buildTopology(prim, weldTolerance(diagonal));
  const size_t n = s.topology.points();
  s.points.resize(n);
  for (size_t p = 0; p < n; ++p) s.points[p] = prim.positions[s.topology.members[p][0]];
  const auto raw = prim.triangles();
  for (size_t i = 0; i + 2 < raw.size(); i += 3) {
    const glm::uvec3 t(s.topology.weld[raw[i]], s.topology.weld[raw[i + 1]], s.topology.weld[raw[i + 2]]);
    if (degenerateTriangle(s.points, t, s.size)) ++s.degenerate;
    else s.triangles.push_back(t);
  }
  return s;
}

}  // namespace skin
