#pragma once
// A bounding-volume hierarchy over a mesh's triangles, shared by everything that asks the
// surface a spatial question: picking (the nearest triangle a ray hits), bone heat (does a
// segment cross the surface) and the brushes (which vertices lie within a sphere).
//
// The tree is built once for a triangle list; when only the vertices move (a new pose) refit()
// recomputes the boxes bottom-up and keeps the tree, which costs about one pass over the
// vertices instead of a build. Positions are passed to every query rather than kept, so one
// tree serves the posed surface of any pose it was last refitted to.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace skin {

class TriangleBvh {
 public:
  TriangleBvh() = default;
  // Triangles index `positions`; degenerate ones are kept (queries skip what they cannot hit).
  TriangleBvh(const std::vector<glm::vec3>& positions, const std::vector<glm::uvec3>& triangles);
  // The same from a flat index list, three per triangle (a primitive's triangles()).
  static TriangleBvh fromIndexList(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices);

  // The boxes for new positions of the same vertices. `threads` as in parallel_for.h.
  void refit(const std::vector<glm::vec3>& positions, int threads = 1);
  // The boxes after only `vertices` moved (a brush changed their weights): their leaves and
  // those leaves' ancestors, at a cost that follows the vertices, not the mesh.
  void refitVertices(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& vertices);

  bool empty() const { return nodes_.empty(); }
  size_t triangleCount() const { return triangles_.size(); }
  size_t nodeCount() const { return nodes_.size(); }

  // The nearest triangle the ray origin + t dir (t > 0, t < maxT) hits, either face.
  struct RayHit {
    bool hit = false;
    uint32_t triangle = 0;  // index into the triangles given at construction
    float t = 0, u = 0, v = 0;  // barycentrics: the hit is (1-u-v) a + u b + v c
  };
  RayHit raycast(const std::vector<glm::vec3>& positions, const glm::vec3& origin, const glm::vec3& dir,
                 float maxT = 1e30f) const;

  // True when the open segment a->b crosses a triangle that does not use vertex `ignore`
  // (the segment's own ends, within 1e-4 of its length, do not count).
  bool crosses(const std::vector<glm::vec3>& positions, const glm::vec3& a, const glm::vec3& b, uint32_t ignore) const;

  // Calls fn(vertex) for every vertex of the triangles whose leaf box meets the sphere: a
  // superset of the vertices within `radius` of `center`, some more than once. The caller
  // measures the distance and removes repeats; the cost follows the sphere, not the mesh.
  template <class Fn>
  void forEachVertexNear(const glm::vec3& center, float radius, Fn&& fn) const {
    if (nodes_.empty()) return;
    uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top) {
      const Node& n = nodes_[stack[--top]];
      const glm::vec3 nearest = glm::clamp(center, n.lo, n.hi);
      const glm::vec3 d = nearest - center;
      if (glm::dot(d, d) > radius * radius) continue;
      if (n.count) {
        for (uint32_t i = leafVertexStart_[n.leaf]; i < leafVertexStart_[n.leaf + 1]; ++i) fn(leafVertices_[i]);
      } else if (top < 62) {
        stack[top++] = n.first;
        stack[top++] = n.first + 1;
      }
    }
  }

 private:
  struct Node {
    glm::vec3 lo{0.0f}, hi{0.0f};
    uint32_t first = 0;  // a leaf: its first triangle slot; else its left child (right = first + 1)
    uint32_t count = 0;  // triangles in a leaf; 0 for an inner node
    uint32_t leaf = 0;   // a leaf's number (into leafVertexStart_)
  };
  void build(const std::vector<glm::vec3>& positions);

  std::vector<Node> nodes_;               // parents before children: refit walks it backwards
  std::vector<glm::uvec3> triangles_;     // in leaf order
  std::vector<uint32_t> triangleIds_;     // leaf order -> the caller's triangle index
  std::vector<uint32_t> leafVertexStart_; // leaf -> its distinct vertices in leafVertices_
  std::vector<uint32_t> leafVertices_;
  std::vector<uint32_t> leafNodes_;       // leaf -> its node
  std::vector<uint32_t> parent_;          // node -> its parent (the root: itself)
  std::vector<uint32_t> vertexLeafStart_; // vertex -> the leaves holding it, in vertexLeaves_
  std::vector<uint32_t> vertexLeaves_;
  std::vector<uint32_t> nodeMark_;        // refitVertices' scratch: nodes collected in this call
  uint32_t markEpoch_ = 0;
};

}  // namespace skin
