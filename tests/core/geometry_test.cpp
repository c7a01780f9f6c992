// The geometry every tool shares: bounds of a point set, a node's slot in a skin, welding seams,
// leaving degenerate triangles out, connected components, the cotangent Laplacian and its mass
// matrix (checked against hand-computed entries), and the one default for envelopes.
#include <gtest/gtest.h>

#include <cmath>

#include "core/mesh/bounds.h"
#include "core/mesh/components.h"
#include "core/mesh/laplacian.h"
#include "core/mesh/surface.h"
#include "core/rig/generate.h"
#include "core/skinning/skin_model.h"
#include "core/weights/envelope.h"

namespace skin {
namespace {

TEST(Bounds, OfAPointSet) {
  const Bounds b = boundsOf({{1, -2, 3}, {-1, 4, 0}, {0, 0, 5}});
  EXPECT_EQ(b.min, glm::vec3(-1, -2, 0));
  EXPECT_EQ(b.max, glm::vec3(1, 4, 5));
  EXPECT_FLOAT_EQ(b.diagonal(), std::sqrt(4.0f + 36.0f + 25.0f));
  EXPECT_TRUE(boundsOf({}).empty());
  EXPECT_EQ(boundsOf({}).diagonal(), 0.0f);
  EXPECT_EQ(boundsOf({{2, 2, 2}}).diagonal(), 0.0f);  // one point: a box, not empty
  EXPECT_FALSE(boundsOf({{2, 2, 2}}).empty());
}

TEST(Weld, ToleranceIsAMillionthOfTheSizeAndNeverBelow1e9) {
  EXPECT_FLOAT_EQ(weldTolerance(2.0f), 2e-6f);
  EXPECT_FLOAT_EQ(weldTolerance(175.0f), 175e-6f);
  EXPECT_FLOAT_EQ(weldTolerance(1e-5f), 1e-9f);
  EXPECT_FLOAT_EQ(weldTolerance(0.0f), 1e-9f);
}

TEST(Skin, SlotOfANode) {
  Skin s;
  s.joints = {7, 3, 12};
  EXPECT_EQ(skinSlotOf(s, 7), 0);
  EXPECT_EQ(skinSlotOf(s, 12), 2);
  EXPECT_EQ(skinSlotOf(s, 4), -1);
  EXPECT_EQ(skinSlotOf(s, -1), -1);
  EXPECT_EQ(skinSlotOf(Skin{}, 0), -1);
}

// A unit quad of two triangles whose shared edge is split by a seam: the copies sit `offset`
// away from their originals.
Primitive seamQuad(float offset) {
  Primitive p;
  const glm::vec3 d(offset, 0, 0);
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, glm::vec3(1, 0, 0) + d, glm::vec3(0, 1, 0) + d, {1, 1, 0}};
  p.indices = {0, 1, 2, 3, 5, 4};
  return p;
}

TEST(Weld, ASplitSeamBecomesOneSurface) {
  const Primitive p = seamQuad(1e-7f);  // inside the tolerance, a millionth of the diagonal (1.4e-6)
  const Topology t = weldTopology(p);
  ASSERT_EQ(t.points(), 4u);
  EXPECT_EQ(t.weld[1], t.weld[3]);
  EXPECT_EQ(t.weld[2], t.weld[4]);
  EXPECT_EQ(t.members[t.weld[1]], (std::vector<uint32_t>{1, 3}));
  EXPECT_EQ(t.neighbours[t.weld[1]], (std::vector<uint32_t>{t.weld[0], t.weld[2], t.weld[5]}));
  EXPECT_EQ(connectedComponents(t.neighbours).count(), 1u);

  const WeldedSurface s = weldSurface(p);
  EXPECT_EQ(s.points.size(), 4u);
  ASSERT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.degenerate, 0u);
  // The second triangle now shares its corners with the first.
  EXPECT_EQ(s.triangles[1], glm::uvec3(t.weld[1], t.weld[5], t.weld[2]));
  EXPECT_EQ(s.points[t.weld[3]], p.positions[1]);  // a point stands where its first vertex is

  // A gap wider than the tolerance stays open: two islands.
  const Topology open = weldTopology(seamQuad(1e-3f));
  EXPECT_EQ(open.points(), 6u);
  EXPECT_EQ(connectedComponents(open.neighbours).count(), 2u);
}

TEST(Weld, DegenerateTrianglesAreLeftOutAndCounted) {
  Primitive p = seamQuad(0.0f);
  p.positions.push_back({0.5f, 0.0f, 0.0f});  // on the edge 0-1: a zero-area triangle
  p.indices.insert(p.indices.end(), {0, 0, 5, /* repeated corner */ 1, 3, 2, /* welded corners */ 0, 6, 1 /* flat */});
  const WeldedSurface s = weldSurface(p);
  EXPECT_EQ(s.triangles.size(), 2u);
  EXPECT_EQ(s.degenerate, 3u);
  EXPECT_TRUE(degenerateTriangle(s.points, {0, 0, 1}, s.size));
  EXPECT_FALSE(degenerateTriangle(s.points, s.triangles[0], s.size));
}

TEST(Components, OfTwoDisjointTriangles) {
  Primitive p;
  p.positions = {{5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  p.indices = {3, 4, 5, 0, 1, 2};
  const Topology t = weldTopology(p);
  const Components c = connectedComponents(t.neighbours);
  ASSERT_EQ(c.count(), 2u);
  // Numbered by their lowest point, members ascending, whatever order the triangles came in.
  EXPECT_EQ(c.members[0], (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(c.members[1], (std::vector<uint32_t>{3, 4, 5}));
  EXPECT_EQ(c.of, (std::vector<uint32_t>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(island(t, 4), (std::vector<uint32_t>{3, 4, 5}));
  EXPECT_TRUE(island(t, 99).empty());
  // A point on no edge is an island of its own.
  EXPECT_EQ(connectedComponents({{1}, {0}, {}}).count(), 2u);
  EXPECT_EQ(connectedComponents({}).count(), 0u);
}

void expectSymmetricWithZeroRowSums(const Eigen::SparseMatrix<double>& L) {
  const Eigen::MatrixXd d(L);
  EXPECT_NEAR((d - d.transpose()).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(d.rowwise().sum().cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(Laplacian, RegularTetrahedron) {
  // Every angle is 60 degrees (cot = 1/sqrt 3) and every edge has two faces:
  // L_ij = -(1/sqrt3 + 1/sqrt3) / 2 = -1/sqrt3, L_ii = 3/sqrt3 = sqrt3. Each corner's mass is a
  // third of the three faces around it: one face's area, sqrt3/4 a^2 (a = 2 sqrt2 here).
  const std::vector<glm::vec3> pts = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const std::vector<glm::uvec3> tris = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  const CotangentLaplacian c = cotangentLaplacian(pts, tris);
  ASSERT_EQ(c.L.rows(), 4);
  expectSymmetricWithZeroRowSums(c.L);
  const double r3 = std::sqrt(3.0);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) EXPECT_NEAR(c.L.coeff(i, j), i == j ? r3 : -1.0 / r3, 1e-6) << i << "," << j;
  const double faceArea = r3 / 4.0 * 8.0;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(c.mass[i], faceArea, 1e-5);
  EXPECT_NEAR(c.massMatrix().coeff(2, 2), faceArea, 1e-5);
  EXPECT_EQ(c.massMatrix().nonZeros(), 4);
}

TEST(Laplacian, FlatGridIsTheFivePointStencilAndExactOnLinearFunctions) {
  // A 4x4 grid of unit squares, each cut along the same diagonal: axis edges face two 45-degree
  // angles (weight 1), diagonals two right angles (weight 0). An interior point: 4 on the
  // diagonal, -1 to its four axis neighbours.
  const int k = 5;
  std::vector<glm::vec3> pts;
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x) pts.push_back({float(x), float(y), 0.0f});
  std::vector<glm::uvec3> tris;
  for (uint32_t y = 0; y + 1 < k; ++y)
    for (uint32_t x = 0; x + 1 < k; ++x) {
      const uint32_t a = y * k + x;
      tris.push_back({a, a + 1, a + k + 1});
      tris.push_back({a, a + k + 1, a + k});
    }
  const CotangentLaplacian c = cotangentLaplacian(pts, tris);
  expectSymmetricWithZeroRowSums(c.L);
  const int centre = 2 * k + 2;
  EXPECT_NEAR(c.L.coeff(centre, centre), 4.0, 1e-9);
  for (int nb : {centre - 1, centre + 1, centre - k, centre + k}) EXPECT_NEAR(c.L.coeff(centre, nb), -1.0, 1e-9);
  EXPECT_NEAR(c.L.coeff(centre, centre + k + 1), 0.0, 1e-9);  // the diagonal
  // Six triangles of area 1/2 meet at an interior point: mass 6 * 1/2 / 3 = 1.
  EXPECT_NEAR(c.mass[centre], 1.0, 1e-9);
  EXPECT_NEAR(c.mass.sum(), double((k - 1) * (k - 1)), 1e-9);  // the masses share out the area
  // Linear precision: a linear function is harmonic at every interior point.
  Eigen::VectorXd f(k * k);
  for (int i = 0; i < k * k; ++i) f[i] = 2.0 * pts[i].x - 3.0 * pts[i].y + 1.0;
  const Eigen::VectorXd lf = c.L * f;
  for (int y = 1; y + 1 < k; ++y)
    for (int x = 1; x + 1 < k; ++x) EXPECT_NEAR(lf[y * k + x], 0.0, 1e-9);
}

TEST(Envelopes, OneDefaultPerSkinFromEveryPrimitiveOnce) {
  Model m = makeCandyWrapperRig();
  // A second primitive far from the bones, and a second node drawing the same mesh.
  Primitive far = m.meshes[0].primitives[0];
  for (auto& q : far.positions) q += glm::vec3(0, 3, 0);
  m.meshes[0].primitives.push_back(far);
  Node again = m.nodes[2];
  m.nodes.push_back(again);
  m.scenes[0].roots.push_back(static_cast<int>(m.nodes.size()) - 1);
  ASSERT_EQ(skinnedDraws(m).size(), 4u);
  EXPECT_EQ(skinnedPrimitives(m, 0), (std::vector<std::pair<int, int>>{{0, 0}, {0, 1}}));
  EXPECT_TRUE(skinnedPrimitives(m, 1).empty());

  const auto bones = weights::skinBones(m, m.skins[0]);
  std::vector<glm::vec3> all = m.meshes[0].primitives[0].positions;
  all.insert(all.end(), far.positions.begin(), far.positions.end());
  const auto expected = weights::defaultEnvelopes(bones, all);
  const auto got = weights::skinDefaultEnvelopes(m, 0, bones);
  ASSERT_EQ(got.size(), bones.size());
  for (size_t b = 0; b < bones.size(); ++b) {
    EXPECT_EQ(got[b].inner, expected[b].inner);
    EXPECT_EQ(got[b].outer, expected[b].outer);
  }
  // Not what either primitive alone would give: every part of the skin shares one set of radii.
  EXPECT_GT(got[0].inner, weights::defaultEnvelopes(bones, m.meshes[0].primitives[0].positions)[0].inner);
}

}  // namespace
}  // namespace skin
