// The triangle tree against the brute force it replaces: the same nearest hits, the same segment
// crossings, every vertex in a sphere reached, and refits (whole and per vertex) that leave it
// answering as a tree built anew would.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "core/mesh/raycast.h"
#include "core/mesh/triangle_bvh.h"

namespace skin {
namespace {

// A bumpy grid of side x side vertices, folded so that rays meet several layers.
struct Grid {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
};
Grid makeGrid(int side, float fold) {
  Grid g;
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const float u = static_cast<float>(x) / (side - 1), v = static_cast<float>(y) / (side - 1);
      g.positions.push_back({u, v, 0.1f * std::sin(7.0f * u) * std::cos(5.0f * v) + fold * std::sin(3.14159f * u)});
    }
  for (int y = 0; y + 1 < side; ++y)
    for (int x = 0; x + 1 < side; ++x) {
      const uint32_t a = y * side + x, b = a + 1, c = a + side, d = c + 1;
      g.indices.insert(g.indices.end(), {a, b, c, b, d, c});
    }
  return g;
}

std::vector<glm::uvec3> asTriangles(const std::vector<uint32_t>& idx) {
  std::vector<glm::uvec3> t;
  for (size_t i = 0; i + 2 < idx.size(); i += 3) t.push_back({idx[i], idx[i + 1], idx[i + 2]});
  return t;
}

void expectSameHits(const Grid& g, const TriangleBvh& bvh, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.2f, 1.2f);
  int hits = 0;
  for (int i = 0; i < 400; ++i) {
    const glm::vec3 origin(u(rng), u(rng), 2.0f);
    const glm::vec3 dir = glm::normalize(glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, -2.0f));
    const RayHit brute = raycast({{&g.positions, &g.indices, nullptr}}, origin, dir);
    const RayHit tree = raycast({{&g.positions, &g.indices, &bvh}}, origin, dir);
    ASSERT_EQ(brute.hit, tree.hit) << i;
    if (!brute.hit) continue;
    ++hits;
    EXPECT_EQ(brute.triangle, tree.triangle) << i;
    EXPECT_EQ(brute.nearestVertex, tree.nearestVertex) << i;
    EXPECT_FLOAT_EQ(brute.distance, tree.distance) << i;
  }
  EXPECT_GT(hits, 100);  // the rays do meet the surface, so the comparison means something
}

TEST(TriangleBvh, FindsTheNearestHitTheBruteForceFinds) {
  const Grid g = makeGrid(60, 0.3f);
  const TriangleBvh bvh = TriangleBvh::fromIndexList(g.positions, g.indices);
  EXPECT_EQ(bvh.triangleCount(), g.indices.size() / 3);
  expectSameHits(g, bvh, 1);
}

TEST(TriangleBvh, ARefitAnswersAsATreeBuiltForTheNewPositions) {
  Grid g = makeGrid(50, 0.0f);
  TriangleBvh bvh = TriangleBvh::fromIndexList(g.positions, g.indices);
  // A new pose: the sheet folds up (every box moves and grows).
  const Grid folded = makeGrid(50, 0.5f);
  g.positions = folded.positions;
  bvh.refit(g.positions, 2);
  expectSameHits(g, bvh, 2);
}

TEST(TriangleBvh, RefittingOnlyTheMovedVerticesMatchesAWholeRefit) {
  Grid g = makeGrid(50, 0.2f);
  TriangleBvh part = TriangleBvh::fromIndexList(g.positions, g.indices);
  // A brush pushed a patch of vertices up by 0.4 (beyond their old boxes).
  std::vector<uint32_t> moved;
  for (uint32_t v = 0; v < g.positions.size(); ++v)
    if (glm::length(glm::vec2(g.positions[v]) - glm::vec2(0.5f, 0.5f)) < 0.1f) {
      g.positions[v].z += 0.4f;
      moved.push_back(v);
    }
  ASSERT_GT(moved.size(), 20u);
  // A ray skimming across the raised patch, above where it was: a tree with the old boxes
  // misses it (the test can tell a stale tree), a refitted one hits what the brute force hits.
  uint32_t top = moved.front();
  for (uint32_t v : moved)
    if (g.positions[v].z > g.positions[top].z) top = v;
  const glm::vec3 origin(-0.5f, g.positions[top].y, g.positions[top].z - 0.02f), across(1, 0, 0);
  const RayHit brute = raycast({{&g.positions, &g.indices, nullptr}}, origin, across);
  ASSERT_TRUE(brute.hit);
  const RayHit stale = raycast({{&g.positions, &g.indices, &part}}, origin, across);
  EXPECT_FALSE(stale.hit && stale.distance == brute.distance);
  part.refitVertices(g.positions, moved);
  expectSameHits(g, part, 3);
  const RayHit fresh = raycast({{&g.positions, &g.indices, &part}}, origin, across);
  ASSERT_TRUE(fresh.hit);
  EXPECT_EQ(fresh.triangle, brute.triangle);
  EXPECT_FLOAT_EQ(fresh.distance, brute.distance);
}

TEST(TriangleBvh, SegmentCrossingsAgreeWithTestingEveryTriangle) {
  const Grid g = makeGrid(30, 0.3f);
  const auto tris = asTriangles(g.indices);
  const TriangleBvh bvh(g.positions, tris);
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-0.2f, 1.2f);
  // Brute force: each triangle alone, in a tree of one triangle (one leaf, no culling).
  std::vector<TriangleBvh> single;
  for (const auto& t : tris) single.emplace_back(g.positions, std::vector<glm::uvec3>{t});
  int crossing = 0;
  for (int i = 0; i < 300; ++i) {
    const glm::vec3 a(u(rng), u(rng), u(rng) - 0.3f), b(u(rng), u(rng), u(rng) - 0.3f);
    bool brute = false;
    for (const auto& t : single) brute = brute || t.crosses(g.positions, a, b, UINT32_MAX);
    EXPECT_EQ(bvh.crosses(g.positions, a, b, UINT32_MAX), brute) << i;
    crossing += brute;
  }
  EXPECT_GT(crossing, 20);
  EXPECT_LT(crossing, 280);
}

TEST(TriangleBvh, ASphereQueryReachesEveryVertexInside) {
  const Grid g = makeGrid(40, 0.2f);
  const TriangleBvh bvh = TriangleBvh::fromIndexList(g.positions, g.indices);
  for (const glm::vec3 c : {glm::vec3(0.5f, 0.5f, 0.2f), glm::vec3(0.0f, 0.0f, 0.0f), glm::vec3(0.9f, 0.2f, 0.1f)}) {
    std::set<uint32_t> reached;
    size_t visits = 0;
    bvh.forEachVertexNear(c, 0.15f, [&](uint32_t v) {
      reached.insert(v);
      ++visits;
    });
    size_t inside = 0;
    for (uint32_t v = 0; v < g.positions.size(); ++v)
      if (glm::length(g.positions[v] - c) < 0.15f) {
        ++inside;
        EXPECT_TRUE(reached.count(v)) << v;
      }
    // A superset that follows the sphere, not the mesh.
    EXPECT_LT(reached.size(), g.positions.size() / 4);
    EXPECT_GE(reached.size(), inside);
    EXPECT_LT(visits, 8 * reached.size() + 8);
  }
}

TEST(TriangleBvh, AnEmptyOrDegenerateMeshIsHarmless) {
  const std::vector<glm::vec3> none;
  const TriangleBvh empty(none, {});
  EXPECT_TRUE(empty.empty());
  EXPECT_FALSE(empty.raycast(none, glm::vec3(0), glm::vec3(0, 0, -1)).hit);
  EXPECT_FALSE(empty.crosses(none, glm::vec3(0), glm::vec3(1), 0));
  // Every triangle on one point: one leaf, nothing to hit.
  const std::vector<glm::vec3> point(3, glm::vec3(0.5f));
  const TriangleBvh flat(point, std::vector<glm::uvec3>(20, glm::uvec3(0, 1, 2)));
  EXPECT_FALSE(flat.raycast(point, glm::vec3(0.5f, 0.5f, 2), glm::vec3(0, 0, -1)).hit);
  int n = 0;
  flat.forEachVertexNear(glm::vec3(0.5f), 0.1f, [&](uint32_t) { ++n; });
  EXPECT_EQ(n, 3);
}

}  // namespace
}  // namespace skin
