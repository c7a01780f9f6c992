#include "core/mesh/topology.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/bounds.h"
#include "core/mesh/components.h"

namespace skin {
namespace {

constexpr uint32_t kNone = 0xFFFFFFFFu;

// Welded points by grid cell: an open-addressing table from a cell to the last point made in
// it, the points of a cell chained through `next`. Flat arrays, because a map of vectors cost
// 5 s at 1M vertices (an allocation per cell and 27 lookups per vertex).
class CellTable {
 public:
  explicit CellTable(size_t points) {
    size_t size = 16;
    while (size < 2 * points) size *= 2;
    cells_.resize(size);
    heads_.assign(size, kNone);
    mask_ = size - 1;
  }
  // The last point added to `c`, or kNone.
  uint32_t head(const glm::ivec3& c) const {
    for (size_t i = hash(c) & mask_;; i = (i + 1) & mask_) {
      if (heads_[i] == kNone) return kNone;
      if (cells_[i] == c) return heads_[i];
    }
  }
  uint32_t next(uint32_t point) const { return next_[point]; }
  void add(const glm::ivec3& c, uint32_t point) {
    size_t i = hash(c) & mask_;
    while (heads_[i] != kNone && cells_[i] != c) i = (i + 1) & mask_;
    if (next_.size() <= point) next_.resize(point + 1, kNone);
    next_[point] = heads_[i];
    cells_[i] = c;
    heads_[i] = point;
  }

 private:
  static size_t hash(const glm::ivec3& c) {
    const uint64_t h = (static_cast<uint64_t>(static_cast<uint32_t>(c.x)) * 0x9E3779B97F4A7C15ull) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(c.y)) * 0xC2B2AE3D27D4EB4Full) ^
                       (static_cast<uint64_t>(static_cast<uint32_t>(c.z)) * 0x165667B19E3779F9ull);
    return static_cast<size_t>(h ^ (h >> 29));
  }
  std::vector<glm::ivec3> cells_;
  std::vector<uint32_t> heads_;
  std::vector<uint32_t> next_;
  size_t mask_ = 0;
};

}  // namespace

Topology buildTopology(const Primitive& prim, float tolerance) {
  Topology t;
  const size_t n = prim.vertexCount();
  t.weld.assign(n, 0);
  // A grid of cells 16 tolerances wide: a vertex joins a point within tolerance in its own cell
  // or, when it lies within tolerance of a cell's face, in the cell beyond (so most vertices
  // look in one cell). Cells at least a millionth of the extent, so coordinates divided by them
  // stay far inside int range (a larger cell only means more candidates per cell; the test is
  // the exact distance). Of several points within tolerance the vertex joins the first made.
  const float extent = boundsOf(prim.positions).diagonal();
  const float cell = std::max({16.0f * tolerance, extent * 1e-6f, 1e-12f});
  // The reach in cells, with a margin for rounding: looking in a cell too many costs a lookup.
  const float reach = std::min(1.0f, tolerance / cell * 1.01f + 1e-4f);
  CellTable grid(n);
  std::vector<glm::vec3> firsts;  // each point's first member's position
  firsts.reserve(n);
  std::vector<uint32_t> counts;
  counts.reserve(n);
  for (size_t v = 0; v < n; ++v) {
    const glm::vec3 p = prim.positions[v];
    const glm::vec3 q = p / cell;
    const glm::vec3 f = glm::floor(q);
    const glm::ivec3 c(f);
    glm::ivec3 lo(0), hi(0);
    for (int a = 0; a < 3; ++a) {
      const float within = q[a] - f[a];
      if (within < reach) lo[a] = -1;
      if (within > 1.0f - reach) hi[a] = 1;
    }
    uint32_t found = kNone;
    for (int dx = lo.x; dx <= hi.x; ++dx)
      for (int dy = lo.y; dy <= hi.y; ++dy)
        for (int dz = lo.z; dz <= hi.z; ++dz)
          for (uint32_t point = grid.head(c + glm::ivec3(dx, dy, dz)); point != kNone; point = grid.next(point))
            if (point < found && glm::length(firsts[point] - p) <= tolerance) found = point;
    if (found == kNone) {
      found = static_cast<uint32_t>(firsts.size());
      firsts.push_back(p);
      counts.push_back(0);
      grid.add(c, found);
    }
    t.weld[v] = found;
    ++counts[found];
  }
  // Members ascending: vertices in order, each appended to its point.
  t.members.resize(firsts.size());
  for (size_t point = 0; point < counts.size(); ++point) t.members[point].reserve(counts[point]);
  for (size_t v = 0; v < n; ++v) t.members[t.weld[v]].push_back(static_cast<uint32_t>(v));
  // Neighbours: every edge from both ends, counted first so each list is allocated once.
  const auto tris = prim.triangles();
  std::fill(counts.begin(), counts.end(), 0);
  auto forEachEdge = [&](auto&& visit) {
    for (size_t i = 0; i + 2 < tris.size(); i += 3)
      for (int e = 0; e < 3; ++e) {
        const uint32_t a = t.weld[tris[i + e]], b = t.weld[tris[i + (e + 1) % 3]];
        if (a != b) visit(a, b);  // else a degenerate edge
      }
  };
  forEachEdge([&](uint32_t a, uint32_t b) {
    ++counts[a];
    ++counts[b];
  });
  t.neighbours.resize(firsts.size());
  for (size_t point = 0; point < counts.size(); ++point) t.neighbours[point].reserve(counts[point]);
  forEachEdge([&](uint32_t a, uint32_t b) {
    t.neighbours[a].push_back(b);
    t.neighbours[b].push_back(a);
  });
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
