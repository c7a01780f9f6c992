// Welding by position (core/mesh/topology.h) against the definition, by brute force: each
// vertex in turn joins the first point made whose first vertex lies within the tolerance, else
// starts a point. Clusters are placed on the grid's cell faces and corners, where a lookup that
// missed a neighbouring cell would split a point, and just outside the tolerance, where one
// that looked too far would join two.
#include <gtest/gtest.h>

#include <random>

#include "core/mesh/topology.h"

namespace skin {
namespace {

std::vector<uint32_t> bruteForceWeld(const std::vector<glm::vec3>& positions, float tolerance) {
  std::vector<uint32_t> weld(positions.size());
  std::vector<glm::vec3> firsts;
  for (size_t v = 0; v < positions.size(); ++v) {
    uint32_t found = static_cast<uint32_t>(firsts.size());
    for (size_t p = 0; p < firsts.size(); ++p)
      if (glm::length(firsts[p] - positions[v]) <= tolerance) {
        found = static_cast<uint32_t>(p);
        break;
      }
    if (found == firsts.size()) firsts.push_back(positions[v]);
    weld[v] = found;
  }
  return weld;
}

TEST(Weld, MatchesTheDefinitionAtCellFacesAndAtTheTolerance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  const float tolerance = 1e-3f;
  Primitive prim;
  // The grid's cells are 16 tolerances wide from the origin: centres on their faces and corners.
  const float cell = 16.0f * tolerance;
  for (int i = 0; i < 300; ++i) {
    glm::vec3 centre(unit(rng), unit(rng), unit(rng));
    if (i % 3 == 0) centre = glm::round(centre / cell) * cell;  // a corner
    else if (i % 3 == 1) centre.x = std::round(centre.x / cell) * cell;  // a face
    const int copies = 1 + i % 4;
    for (int c = 0; c < copies; ++c) {
      const glm::vec3 dir = glm::normalize(glm::vec3(unit(rng), unit(rng), unit(rng)) + glm::vec3(1e-3f));
      // Inside (0.45 of the tolerance from the centre: within it of each other's first) or,
      // for every fourth, just outside the tolerance from the centre.
      const float r = (c == 3) ? 1.02f * tolerance : 0.45f * tolerance * (unit(rng) * 0.5f + 0.5f);
      prim.positions.push_back(centre + r * dir);
    }
  }
  std::shuffle(prim.positions.begin(), prim.positions.end(), rng);
  for (uint32_t v = 0; v + 2 < prim.positions.size(); v += 3) prim.indices.insert(prim.indices.end(), {v, v + 1, v + 2});
  const Topology t = buildTopology(prim, tolerance);
  EXPECT_EQ(t.weld, bruteForceWeld(prim.positions, tolerance));
  size_t welded = 0;
  for (size_t p = 0; p < t.points(); ++p) {
    ASSERT_FALSE(t.members[p].empty());
    EXPECT_TRUE(std::is_sorted(t.members[p].begin(), t.members[p].end()));
    for (uint32_t v : t.members[p]) EXPECT_EQ(t.weld[v], p);
    welded += t.members[p].size() > 1;
    for (uint32_t q : t.neighbours[p]) {
      EXPECT_NE(q, p);
      EXPECT_TRUE(std::binary_search(t.neighbours[q].begin(), t.neighbours[q].end(), static_cast<uint32_t>(p)));
    }
  }
  EXPECT_GT(welded, 100u) << "the clusters weld";
  EXPECT_GT(t.points(), 300u) << "and the copies outside the tolerance stay apart";
}

TEST(Weld, NeighboursAreTheWeldedEdgesOnce) {
  // Two triangles sharing an edge through duplicated vertices (a UV seam), and a degenerate one.
  Primitive prim;
  prim.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 2, 0}, {2, 2, 0}, {3, 2, 0}};
  prim.indices = {0, 1, 2, 3, 5, 4, 6, 7, 8};
  const Topology t = buildTopology(prim);
  ASSERT_EQ(t.points(), 6u);
  EXPECT_EQ(t.weld, (std::vector<uint32_t>{0, 1, 2, 1, 2, 3, 4, 4, 5}));
  EXPECT_EQ(t.members[1], (std::vector<uint32_t>{1, 3}));
  EXPECT_EQ(t.neighbours[0], (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(t.neighbours[1], (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(t.neighbours[4], (std::vector<uint32_t>{5}));  // the degenerate edge is no edge
}

}  // namespace
}  // namespace skin
