#include "core/weights/heat.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/mesh/bounds.h"
#include "core/mesh/components.h"
#include "core/mesh/laplacian.h"
#include "core/mesh/surface.h"

namespace skin::weights {
namespace {

// A bounding-volume hierarchy over triangles, for "does this segment cross the surface".
class TriangleBvh {
 public:
  TriangleBvh(const std::vector<glm::vec3>& points, const std::vector<glm::uvec3>& tris) : p_(points), t_(tris) {
    order_.resize(tris.size());
    std::iota(order_.begin(), order_.end(), 0u);
    centroid_.resize(tris.size());
    for (size_t i = 0; i < tris.size(); ++i) centroid_[i] = (p_[tris[i].x] + p_[tris[i].y] + p_[tris[i].z]) / 3.0f;
    if (!tris.empty()) build(0, static_cast<uint32_t>(tris.size()));
  }

  // True when the open segment a->b crosses a triangle that does not touch `ignore`.
  bool crosses(const glm::vec3& a, const glm::vec3& b, uint32_t ignore) const {
    if (nodes_.empty()) return false;
    const glm::vec3 d = b - a;
    const glm::vec3 inv(1.0f / (std::abs(d.x) > 1e-20f ? d.x : 1e-20f), 1.0f / (std::abs(d.y) > 1e-20f ? d.y : 1e-20f),
                        1.0f / (std::abs(d.z) > 1e-20f ? d.z : 1e-20f));
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const Node& n = nodes_[stack[--top]];
      if (!boxHit(n, a, inv)) continue;
      if (n.count) {
        for (uint32_t i = n.first; i < n.first + n.count; ++i) {
          const glm::uvec3 tr = t_[order_[i]];
          if (tr.x == ignore || tr.y == ignore || tr.z == ignore) continue;
          if (segmentHits(a, d, p_[tr.x], p_[tr.y], p_[tr.z])) return true;
        }
      } else if (top < 62) {
        stack[top++] = n.left;
        stack[top++] = n.left + 1;
      }
    }
    return false;
  }

 private:
  struct Node {
    Bounds box;
    uint32_t left = 0, first = 0, count = 0;
  };

  void build(uint32_t first, uint32_t count) {
    // Iterative over a work list so deep meshes cannot overflow the stack.
    struct Job {
      uint32_t node, first, count;
    };
    nodes_.push_back({});
    std::vector<Job> jobs{{0, first, count}};
    while (!jobs.empty()) {
      const Job j = jobs.back();
      jobs.pop_back();
      Node n;
      Bounds centroids;
      for (uint32_t i = j.first; i < j.first + j.count; ++i) {
        const glm::uvec3 tr = t_[order_[i]];
        for (uint32_t v : {tr.x, tr.y, tr.z}) n.box.add(p_[v]);
        centroids.add(centroid_[order_[i]]);
      }
      const glm::vec3 ext = centroids.max - centroids.min;
      const int axis = ext.x > ext.y && ext.x > ext.z ? 0 : ext.y > ext.z ? 1 : 2;
      if (j.count <= 4 || ext[axis] <= 0.0f) {
        n.first = j.first;
        n.count = j.count;
        nodes_[j.node] = n;
        continue;
      }
      const uint32_t mid = j.first + j.count / 2;
      std::nth_element(order_.begin() + j.first, order_.begin() + mid, order_.begin() + j.first + j.count,
                       [&](uint32_t x, uint32_t y) { return centroid_[x][axis] < centroid_[y][axis]; });
      n.left = static_cast<uint32_t>(nodes_.size());
      nodes_[j.node] = n;
      nodes_.push_back({});
      nodes_.push_back({});
      jobs.push_back({n.left, j.first, mid - j.first});
      jobs.push_back({n.left + 1, mid, j.first + j.count - mid});
    }
  }

  static bool boxHit(const Node& n, const glm::vec3& o, const glm::vec3& inv) {
    float t0 = 0.0f, t1 = 1.0f;
    for (int a = 0; a < 3; ++a) {
      float lo = (n.box.min[a] - o[a]) * inv[a], hi = (n.box.max[a] - o[a]) * inv[a];
      if (lo > hi) std::swap(lo, hi);
      t0 = std::max(t0, lo);
      t1 = std::min(t1, hi);
      if (t0 > t1) return false;
    }
    return true;
  }

  static bool segmentHits(const glm::vec3& o, const glm::vec3& d, const glm::vec3& a, const glm::vec3& b,
                          const glm::vec3& c) {
    const glm::vec3 e1 = b - a, e2 = c - a, pv = glm::cross(d, e2);
    const float det = glm::dot(e1, pv);
    if (std::abs(det) < 1e-20f) return false;
    const float inv = 1.0f / det;
    const glm::vec3 tv = o - a;
    const float u = glm::dot(tv, pv) * inv;
    if (u < 0.0f || u > 1.0f) return false;
    const glm::vec3 qv = glm::cross(tv, e1);
    const float v = glm::dot(d, qv) * inv;
    if (v < 0.0f || u + v > 1.0f) return false;
    const float t = glm::dot(e2, qv) * inv;
    return t > 1e-4f && t < 1.0f - 1e-4f;  // the segment's own ends do not count
  }

  const std::vector<glm::vec3>& p_;
  const std::vector<glm::uvec3>& t_;
  std::vector<uint32_t> order_;
  std::vector<glm::vec3> centroid_;
  std::vector<Node> nodes_;
};

}  // namespace

HeatResult heatWeights(const Primitive& prim, const std::vector<Bone>& bones, int maxInfluences, const Progress& progress) {
  HeatResult r;
  const size_t nv = prim.vertexCount();
  r.weights.resize(nv);
  if (bones.empty() || nv == 0) {
    r.notes.push_back("no bones or no vertices: nothing to weight");
    return r;
  }
  auto report = [&](float share) { return !progress || progress(share); };

  // The welded surface.
  const WeldedSurface surface = weldSurface(prim);
  const Topology& topo = surface.topology;
  const std::vector<glm::vec3>& pts = surface.points;
  const std::vector<glm::uvec3>& tris = surface.triangles;
  const float size = surface.size;
  const size_t n = topo.points();
  if (surface.degenerate) r.notes.push_back(std::to_string(surface.degenerate) + " degenerate triangles left out of the solve");

  // Each point's nearest visible bone (the bones in order of distance, a few tried).
  const TriangleBvh bvh(pts, tris);
  std::vector<int> seen(n, -1), nearest(n, 0);
  std::vector<float> seenDistance(n, 0);
  for (size_t p = 0; p < n; ++p) {
    std::vector<std::pair<float, int>> order;
    for (size_t b = 0; b < bones.size(); ++b) order.emplace_back(distanceToBone(bones[b], pts[p]), static_cast<int>(b));
    std::sort(order.begin(), order.end());
    nearest[p] = order[0].second;
    for (size_t k = 0; k < order.size() && k < 6; ++k) {
      const Bone& b = bones[order[k].second];
      if (!bvh.crosses(pts[p], closestOnBone(b, pts[p]), static_cast<uint32_t>(p))) {
        seen[p] = order[k].second;
        seenDistance[p] = order[k].first;
        break;
      }
    }
    if (seen[p] < 0) ++r.hiddenPoints;
    if (p % 4096 == 0 && !report(0.3f * static_cast<float>(p) / static_cast<float>(n))) {
      r.cancelled = true;
      r.notes.push_back("cancelled");
      return r;
    }
  }

  // Islands: where no point sees a bone, the nearest bone stands in (and the notes say so).
  const Components islands = connectedComponents(topo.neighbours);
  r.islands = islands.count();
  for (size_t id = 0; id < islands.count(); ++id) {
    const auto& members = islands.members[id];
    if (std::any_of(members.begin(), members.end(), [&](uint32_t q) { return seen[q] >= 0; })) continue;
    ++r.fallbackIslands;
    for (uint32_t q : members) {
      seen[q] = nearest[q];
      seenDistance[q] = distanceToBone(bones[nearest[q]], pts[q]);
    }
    r.notes.push_back("island " + std::to_string(id) + " (" + std::to_string(members.size()) +
                      " points) sees no bone: weighted by the nearest bone instead");
  }

  // (L + M H) w_i = M H p_i, L the cotangent Laplacian, M the barycentric areas.
  const CotangentLaplacian lap = cotangentLaplacian(pts, tris);
  std::vector<double> mass(lap.mass.data(), lap.mass.data() + n);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(lap.L.nonZeros()) + n);
  for (Eigen::Index k = 0; k < lap.L.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lap.L, k); it; ++it) entries.emplace_back(it.row(), it.col(), it.value());
  const double minMass = 1e-12 * static_cast<double>(size) * size;
  for (size_t p = 0; p < n; ++p) {
    const double d = std::max<double>(seenDistance[p], 1e-4 * size);
    const double h = seen[p] >= 0 ? 1.0 / (d * d) : 0.0;
    // Points on no triangle (a loose vertex) get a tiny mass so that H still pins them.
    mass[p] = std::max(mass[p], minMass);
    entries.emplace_back(p, p, mass[p] * h);
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(A);
  if (!report(0.45f)) {
    r.cancelled = true;
    r.notes.push_back("cancelled");
    return r;
  }
  std::vector<std::vector<std::pair<uint16_t, float>>> perPoint(n);
  const bool factored = solver.info() == Eigen::Success;
  if (!factored) r.notes.push_back("the heat system could not be factored; every point takes its nearest visible bone");
  for (size_t b = 0; b < bones.size() && factored; ++b) {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    bool any = false;
    for (size_t p = 0; p < n; ++p)
      if (seen[p] == static_cast<int>(b)) {
        const double d = std::max<double>(seenDistance[p], 1e-4 * size);
        rhs[static_cast<Eigen::Index>(p)] = mass[p] / (d * d);
        any = true;
      }
    if (any) {
      const Eigen::VectorXd w = solver.solve(rhs);
      for (size_t p = 0; p < n; ++p) {
        const double x = w[static_cast<Eigen::Index>(p)];
        if (x > 1e-4 && std::isfinite(x)) perPoint[p].emplace_back(static_cast<uint16_t>(bones[b].joint), static_cast<float>(std::min(x, 1.0)));
      }
    }
    if (!report(0.45f + 0.55f * static_cast<float>(b + 1) / static_cast<float>(bones.size()))) {
      r.cancelled = true;
      r.notes.push_back("cancelled");
      return r;
    }
  }
  for (size_t p = 0; p < n; ++p) {
    paint::Influences list;
    for (const auto& [j, w] : perPoint[p]) list.push_back({j, w});
    if (list.empty()) {
      list.push_back({static_cast<uint16_t>(bones[seen[p] >= 0 ? seen[p] : nearest[p]].joint), 1.0f});
      ++r.fallbackVertices;
    }
    keepLargest(list, maxInfluences);
    for (uint32_t v : topo.members[p]) r.weights[v] = list;
  }
  if (r.hiddenPoints)
    r.notes.push_back(std::to_string(r.hiddenPoints) + " points see no bone; their weights diffuse from their neighbours");
  return r;
}

}  // namespace skin::weights
