#include "core/mesh/topology.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/mesh/bounds.h"
#include "core/mesh/components.h"

namespace skin {
namespace {

struct CellHash {
  size_t operator()(const glm::ivec3& c) const {
    return (static_cast<size_t>(c.x) * 73856093u) ^ (static_cast<size_t>(c.y) * 19349663u) ^
           (static_cast<size_t>(c.z) * 83492791u);
  }
};

}  // namespace

Topology buildTopology(const Primitive& prim, float tolerance) {
  Topology t;
  const size_t n = prim.vertexCount();
  t.weld.assign(n, 0);
  // A grid of cells the size of the tolerance: a vertex joins a point within tolerance in its
  // own or a neighbouring cell.
  // Cells at least a millionth of the extent, so coordinates divided by them stay far inside int
  // range (a larger cell only means more candidates per cell; the test is the exact distance).
  const float extent = boundsOf(prim.positions).diagonal();
  const float cell = std::max({tolerance, extent * 1e-6f, 1e-12f});
  std::unordered_map<glm::ivec3, std::vector<uint32_t>, CellHash> grid;
  grid.reserve(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 p = prim.positions[v];
    const glm::ivec3 c(glm::floor(p / cell));
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = grid.find(c + glm::ivec3(dx, dy, dz));
          if (it == grid.end()) continue;
          for (uint32_t point : it->second)
            if (glm::length(prim.positions[t.members[point][0]] - p) <= tolerance) {
              found = static_cast<int>(point);
              break;
            }
        }
    if (found < 0) {
      found = static_cast<int>(t.members.size());
      t.members.emplace_back();
      grid[c].push_back(static_cast<uint32_t>(found));
    }
    t.weld[v] = static_cast<uint32_t>(found);
    t.members[found].push_back(static_cast<uint32_t>(v));
  }
  t.neighbours.assign(t.members.size(), {});
  const auto tris = prim.triangles();
  auto link = [&](uint32_t a, uint32_t b) {
    a = t.weld[a];
    b = t.weld[b];
    if (a == b) return;  // a degenerate edge
    t.neighbours[a].push_back(b);
    t.neighbours[b].push_back(a);
  };
  for (size_t i = 0; i + 2 < tris.size(); i += 3) {
    link(tris[i], tris[i + 1]);
    link(tris[i + 1], tris[i + 2]);
    link(tris[i + 2], tris[i]);
  }
  for (auto& nb : t.neighbours) {
    std::sort(nb.begin(), nb.end());
    nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
  }
  return t;
}

float weldTolerance(float size) { return std::max(size * 1e-6f, 1e-9f); }

Topology weldTopology(const Primitive& prim) {
  return buildTopology(prim, weldTolerance(boundsOf(prim.positions).diagonal()));
}

std::vector<uint32_t> island(const Topology& t, uint32_t seed) {
  if (seed >= t.points()) return {};
  Components c = connectedComponents(t.neighbours);
  return std::move(c.members[c.of[seed]]);
}

}  // namespace skin
