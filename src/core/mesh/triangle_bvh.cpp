#include "core/mesh/triangle_bvh.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <numeric>

#include "core/mesh/ray_triangle.h"
#include "core/util/parallel_for.h"

namespace skin {
namespace {

// Triangles per leaf. Measured on the large rig (bench/skinlab_scale_bench, refit beside one LBS
// pass at 1M vertices): 4 made the refit 1.8x an LBS pass, 8 1.1x, 16 0.84x, since a leaf's
// distinct vertices repeat less between leaves and there are fewer nodes; a pick stays under a
// microsecond.
constexpr uint32_t kLeafSize = 16;

glm::vec3 inverseDirection(const glm::vec3& d, float tiny) {
  return {1.0f / (std::abs(d.x) > tiny ? d.x : tiny), 1.0f / (std::abs(d.y) > tiny ? d.y : tiny),
          1.0f / (std::abs(d.z) > tiny ? d.z : tiny)};
}

// The entry distance of the ray into the box within [0, maxT], or a negative number for a miss.
float boxEntry(const glm::vec3& lo, const glm::vec3& hi, const glm::vec3& o, const glm::vec3& inv, float maxT) {
  float t0 = 0.0f, t1 = maxT;
  for (int a = 0; a < 3; ++a) {
    float n = (lo[a] - o[a]) * inv[a], f = (hi[a] - o[a]) * inv[a];
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return -1.0f;
  }
  return t0;
}

}  // namespace

TriangleBvh::TriangleBvh(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles)
    : triangles_(triangles) {
  if (!triangles_.empty()) build(positions);
}

TriangleBvh TriangleBvh::fromIndexList(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices) {
  std::vector<glm::uvec3> tris(indices.size() / 3);
  for (size_t t = 0; t < tris.size(); ++t) tris[t] = {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]};
  return TriangleBvh(positions, tris);
}

void TriangleBvh::build(const std::vector<glm::vec3>& positions) {
  const size_t count = triangles_.size();
  std::vector<uint32_t> order(count);
  std::iota(order.begin(), order.end(), 0u);
  std::vector<glm::vec3> centroid(count);
  for (size_t i = 0; i < count; ++i) {
    const glm::uvec3 t = triangles_[i];
    centroid[i] = (positions[t.x] + positions[t.y] + positions[t.z]) / 3.0f;
  }
  // Median splits on the longest axis of the centroids, over a work list (no recursion, so a
  // deep tree cannot overflow the stack). Only the split needs the centroids; the boxes come
  // from refit below, one pass over the vertices for the whole tree.
  struct Job {
    uint32_t node, first, count;
  };
  nodes_.clear();
  nodes_.push_back({});
  std::vector<Job> jobs{{0, 0, static_cast<uint32_t>(count)}};
  while (!jobs.empty()) {
    const Job j = jobs.back();
    jobs.pop_back();
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (uint32_t i = j.first; i < j.first + j.count; ++i) {
      lo = glm::min(lo, centroid[order[i]]);
      hi = glm::max(hi, centroid[order[i]]);
    }
    const glm::vec3 ext = hi - lo;
    const int axis = ext.x > ext.y && ext.x > ext.z ? 0 : ext.y > ext.z ? 1 : 2;
    Node& n = nodes_[j.node];
    if (j.count <= kLeafSize || !(ext[axis] > 0.0f)) {
      n.first = j.first;
      n.count = j.count;
      continue;
    }
    const uint32_t mid = j.first + j.count / 2;
    std::nth_element(order.begin() + j.first, order.begin() + mid, order.begin() + j.first + j.count,
                     [&](uint32_t x, uint32_t y) { return centroid[x][axis] < centroid[y][axis]; });
    const uint32_t left = static_cast<uint32_t>(nodes_.size());
    nodes_[j.node].first = left;
    nodes_.push_back({});
    nodes_.push_back({});
    jobs.push_back({left + 1, mid, j.first + j.count - mid});
    jobs.push_back({left, j.first, mid - j.first});
  }
  // Triangles in leaf order, so a leaf reads one run; each leaf's distinct vertices, which the
  // refit and the sphere queries read instead of three corners per triangle.
  std::vector<glm::uvec3> sorted(count);
  triangleIds_.resize(count);
  for (size_t i = 0; i < count; ++i) {
    sorted[i] = triangles_[order[i]];
    triangleIds_[i] = order[i];
  }
  triangles_ = std::move(sorted);
  leafVertexStart_.clear();
  leafVertices_.clear();
  leafNodes_.clear();
  std::vector<uint32_t> corners;
  for (uint32_t k = 0; k < nodes_.size(); ++k) {
    Node& n = nodes_[k];
    if (!n.count) continue;
    n.leaf = static_cast<uint32_t>(leafNodes_.size());
    leafNodes_.push_back(k);
    leafVertexStart_.push_back(static_cast<uint32_t>(leafVertices_.size()));
    corners.clear();
    for (uint32_t i = n.first; i < n.first + n.count; ++i)
      corners.insert(corners.end(), {triangles_[i].x, triangles_[i].y, triangles_[i].z});
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    leafVertices_.insert(leafVertices_.end(), corners.begin(), corners.end());
  }
  leafVertexStart_.push_back(static_cast<uint32_t>(leafVertices_.size()));
  parent_.assign(nodes_.size(), 0);
  for (uint32_t k = 0; k < nodes_.size(); ++k)
    if (!nodes_[k].count) parent_[nodes_[k].first] = parent_[nodes_[k].first + 1] = k;
  // Vertex -> leaves, counted then filled (compressed rows).
  vertexLeafStart_.assign(positions.size() + 1, 0);
  for (uint32_t v : leafVertices_) ++vertexLeafStart_[v + 1];
  for (size_t v = 0; v < positions.size(); ++v) vertexLeafStart_[v + 1] += vertexLeafStart_[v];
  vertexLeaves_.resize(leafVertices_.size());
  std::vector<uint32_t> fill(vertexLeafStart_.begin(), vertexLeafStart_.end() - 1);
  for (uint32_t l = 0; l + 1 < leafVertexStart_.size(); ++l)
    for (uint32_t i = leafVertexStart_[l]; i < leafVertexStart_[l + 1]; ++i) vertexLeaves_[fill[leafVertices_[i]]++] = l;
  refit(positions);
}

void TriangleBvh::refitVertices(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& vertices) {
  if (nodes_.empty()) return;
  // Each leaf once, marked in this call's epoch: no sort of every vertex's leaves (a vertex is
  // in a few, and a dab's vertices share most of theirs).
  if (nodeMark_.size() != nodes_.size()) nodeMark_.assign(nodes_.size(), 0);
  auto nextEpoch = [&] {
    if (++markEpoch_ == 0) {
      std::fill(nodeMark_.begin(), nodeMark_.end(), 0u);
      markEpoch_ = 1;
    }
  };
  nextEpoch();
  std::vector<uint32_t> leaves;
  for (uint32_t v : vertices)
    if (v + 1 < vertexLeafStart_.size())
      for (uint32_t i = vertexLeafStart_[v]; i < vertexLeafStart_[v + 1]; ++i) {
        const uint32_t l = vertexLeaves_[i];
        if (nodeMark_[leafNodes_[l]] == markEpoch_) continue;
        nodeMark_[leafNodes_[l]] = markEpoch_;
        leaves.push_back(l);
      }
  std::vector<uint32_t> touched;
  for (uint32_t l : leaves) {
    Node& n = nodes_[leafNodes_[l]];
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (uint32_t i = leafVertexStart_[l]; i < leafVertexStart_[l + 1]; ++i) {
      lo = glm::min(lo, positions[leafVertices_[i]]);
      hi = glm::max(hi, positions[leafVertices_[i]]);
    }
    n.lo = lo;
    n.hi = hi;
    if (leafNodes_[l] != 0) touched.push_back(parent_[leafNodes_[l]]);
  }
  // Every ancestor once, children before parents: a child's index is above its parent's.
  // A walk up stops at a node already collected: its ancestors are too.
  nextEpoch();
  std::vector<uint32_t> ancestors;
  for (uint32_t k : touched)
    for (; nodeMark_[k] != markEpoch_; k = parent_[k]) {
      nodeMark_[k] = markEpoch_;
      ancestors.push_back(k);
      if (k == 0) break;
    }
  std::sort(ancestors.begin(), ancestors.end(), std::greater<uint32_t>());
  for (uint32_t k : ancestors) {
    Node& n = nodes_[k];
    n.lo = glm::min(nodes_[n.first].lo, nodes_[n.first + 1].lo);
    n.hi = glm::max(nodes_[n.first].hi, nodes_[n.first + 1].hi);
  }
}

void TriangleBvh::refit(const std::vector<glm::vec3>& positions, int threads) {
  if (nodes_.empty()) return;
  parallelFor(
      leafNodes_.size(), threads,
      [&](size_t b, size_t e) {
        for (size_t l = b; l < e; ++l) {
          Node& n = nodes_[leafNodes_[l]];
          glm::vec3 lo(1e30f), hi(-1e30f);
          for (uint32_t i = leafVertexStart_[l]; i < leafVertexStart_[l + 1]; ++i) {
            const glm::vec3& p = positions[leafVertices_[i]];
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
          }
          n.lo = lo;
          n.hi = hi;
        }
      },
      1, 16384);
  // Children come after their parent: backwards, every child is done before its parent.
  for (size_t k = nodes_.size(); k-- > 0;) {
    Node& n = nodes_[k];
    if (n.count) continue;
    n.lo = glm::min(nodes_[n.first].lo, nodes_[n.first + 1].lo);
    n.hi = glm::max(nodes_[n.first].hi, nodes_[n.first + 1].hi);
  }
}

TriangleBvh::RayHit TriangleBvh::raycast(const std::vector<glm::vec3>& pos, const glm::vec3& origin,
                                         const glm::vec3& dir, float maxT) const {
  RayHit best;
  if (nodes_.empty()) return best;
  float bestT = maxT;
  uint32_t bestId = UINT32_MAX;
  const glm::vec3 inv = inverseDirection(dir, 1e-12f);
  uint32_t stack[64];
  int top = 0;
  if (boxEntry(nodes_[0].lo, nodes_[0].hi, origin, inv, bestT) >= 0.0f) stack[top++] = 0;
  while (top) {
    const Node& n = nodes_[stack[--top]];
    if (n.count) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        // Möller-Trumbore, both faces (open meshes show their inside); the same test as the
        // brute-force raycast, and on equal distances the lower triangle wins as it does there.
        float t = 0, u = 0, v = 0;
        if (!rayMeetsTriangle(origin, dir, pos[triangles_[i].x], pos[triangles_[i].y], pos[triangles_[i].z], 1e-14f, t,
                              u, v))
          continue;
        if (t <= 0.0f || t > bestT || (t == bestT && triangleIds_[i] >= bestId)) continue;
        bestT = t;
        bestId = triangleIds_[i];
        best = {true, bestId, t, u, v};
      }
      continue;
    }
    // The nearer child is searched first, so the farther one is often cut by the hit found.
    const Node& l = nodes_[n.first];
    const Node& r = nodes_[n.first + 1];
    const float tl = boxEntry(l.lo, l.hi, origin, inv, bestT);
    const float tr = boxEntry(r.lo, r.hi, origin, inv, bestT);
    if (top > 60) continue;  // deeper than any balanced tree of 2^60 triangles
    if (tl >= 0.0f && tr >= 0.0f) {
      const bool leftFirst = tl <= tr;
      stack[top++] = leftFirst ? n.first + 1 : n.first;
      stack[top++] = leftFirst ? n.first : n.first + 1;
    } else if (tl >= 0.0f) {
      stack[top++] = n.first;
    } else if (tr >= 0.0f) {
      stack[top++] = n.first + 1;
    }
  }
  return best;
}

bool TriangleBvh::crosses(const std::vector<glm::vec3>& pos, const glm::vec3& a, const glm::vec3& b,
                          uint32_t ignore) const {
  if (nodes_.empty()) return false;
  const glm::vec3 d = b - a;
  const glm::vec3 inv = inverseDirection(d, 1e-20f);
  uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top) {
    const Node& n = nodes_[stack[--top]];
    if (boxEntry(n.lo, n.hi, a, inv, 1.0f) < 0.0f) continue;
    if (n.count) {
      for (uint32_t i = n.first; i < n.first + n.count; ++i) {
        const glm::uvec3 tr = triangles_[i];
        if (tr.x == ignore || tr.y == ignore || tr.z == ignore) continue;
        float t = 0, u = 0, v = 0;
        if (!rayMeetsTriangle(a, d, pos[tr.x], pos[tr.y], pos[tr.z], 1e-20f, t, u, v)) continue;
        if (t > 1e-4f && t < 1.0f - 1e-4f) return true;
      }
    } else if (top < 62) {
      stack[top++] = n.first;
      stack[top++] = n.first + 1;
    }
  }
  return false;
}

}  // namespace skin
