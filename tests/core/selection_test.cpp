// Vertex selection for weight work (core/paint/selection.h): what a box or lasso holds, front
// faces only or through, welded copies selected together, growing and shrinking by one ring of
// neighbours, selecting by influence and summarising the selection's influences.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/paint/influences.h"
#include "core/paint/selection.h"

namespace skin {
namespace {

// A strip of quads along x (two triangles each), vertices duplicated along the middle column
// (a seam), all facing +z.
Primitive strip(int quads) {
  Primitive p;
  for (int i = 0; i <= quads; ++i)
    for (int j = 0; j < 2; ++j) p.positions.emplace_back(static_cast<float>(i), static_cast<float>(j), 0.0f);
  const int seam = quads / 2;
  const uint32_t copy0 = static_cast<uint32_t>(p.positions.size());
  p.positions.push_back(p.positions[seam * 2]);
  p.positions.push_back(p.positions[seam * 2 + 1]);
  for (int i = 0; i < quads; ++i) {
    uint32_t a = i * 2, b = i * 2 + 1, c = (i + 1) * 2, d = (i + 1) * 2 + 1;
    if (i == seam) a = copy0, b = copy0 + 1;  // the quads right of the seam use the copies
    p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
  }
  p.normals.assign(p.positions.size(), glm::vec3(0, 0, 1));
  p.influences = 1;
  for (size_t v = 0; v < p.positions.size(); ++v) {
    p.joints.push_back(p.positions[v].x < 2.5f ? 0 : 1);
    p.weights.push_back(1.0f);
  }
  return p;
}

const glm::vec2 kSize{800, 600};

glm::mat4 lookingAtStrip(glm::vec3 eye) {
  return glm::perspective(glm::radians(40.0f), kSize.x / kSize.y, 0.1f, 100.0f) * glm::lookAt(eye, {3, 0.5f, 0}, {0, 1, 0});
}

glm::vec2 pixelOf(const glm::mat4& vp, glm::vec3 p) {
  const glm::vec4 c = vp * glm::vec4(p, 1);
  return {(c.x / c.w * 0.5f + 0.5f) * kSize.x, (0.5f - 0.5f * c.y / c.w) * kSize.y};
}

TEST(Selection, ABoxHoldsWhatItCoversFrontFacesOnlyUnlessThrough) {
  const Primitive p = strip(6);
  const glm::vec3 front(3, 0.5f, 8), back(3, 0.5f, -8);
  const glm::mat4 vp = lookingAtStrip(front);
  // A box around x in [0.5, 2.5]: columns 1 and 2.
  const glm::vec2 a = pixelOf(vp, {0.5f, -0.5f, 0}), b = pixelOf(vp, {2.5f, 1.5f, 0});
  const std::vector<glm::vec2> box = {glm::min(a, b), {glm::max(a, b).x, glm::min(a, b).y}, glm::max(a, b), {glm::min(a, b).x, glm::max(a, b).y}};
  auto inside = paint::verticesInPolygon(p.positions, p.normals, vp, kSize, box, true, front);
  EXPECT_EQ(inside, (std::vector<uint32_t>{2, 3, 4, 5}));
  // Seen from behind, the same box: nothing faces the eye, unless through.
  const glm::mat4 behind = lookingAtStrip(back);
  const glm::vec2 c = pixelOf(behind, {0.5f, -0.5f, 0}), d = pixelOf(behind, {2.5f, 1.5f, 0});
  const std::vector<glm::vec2> box2 = {glm::min(c, d), {glm::max(c, d).x, glm::min(c, d).y}, glm::max(c, d), {glm::min(c, d).x, glm::max(c, d).y}};
  EXPECT_TRUE(paint::verticesInPolygon(p.positions, p.normals, behind, kSize, box2, true, back).empty());
  EXPECT_EQ(paint::verticesInPolygon(p.positions, p.normals, behind, kSize, box2, false, back).size(), 4u);
}

TEST(Selection, ALassoIsItsPolygonAndWeldedCopiesComeAlong) {
  const Primitive p = strip(6);
  const Topology t = buildTopology(p);
  // A triangle lasso around vertex 6 (x = 3, y = 0), where the seam's copy 14 lies too.
  const std::vector<glm::vec2> lasso = {{290, 300}, {310, 300}, {300, 280}};
  EXPECT_TRUE(paint::insidePolygon({300, 295}, lasso));
  EXPECT_FALSE(paint::insidePolygon({300, 305}, lasso));
  EXPECT_FALSE(paint::insidePolygon({285, 299}, lasso));
  const auto flags = paint::selectionOf(t, p.vertexCount(), {6});
  EXPECT_TRUE(flags[6]);
  EXPECT_TRUE(flags[14]) << "the seam's copy of vertex 6";
  EXPECT_EQ(std::count(flags.begin(), flags.end(), 1), 2);
}

TEST(Selection, GrowsAndShrinksByOneRingOfNeighbours) {
  const Primitive p = strip(6);
  const Topology t = buildTopology(p);
  auto flags = paint::selectionOf(t, p.vertexCount(), {6});  // x = 3, y = 0 and its copy
  ASSERT_TRUE(paint::growSelection(t, flags));
  // Now exactly the point and every point one edge away (and all their copies).
  for (size_t v = 0; v < p.vertexCount(); ++v) {
    const bool neighbour = std::find(t.neighbours[t.weld[6]].begin(), t.neighbours[t.weld[6]].end(), t.weld[v]) !=
                           t.neighbours[t.weld[6]].end();
    EXPECT_EQ(static_cast<bool>(flags[v]), neighbour || t.weld[v] == t.weld[6]) << v;
  }
  ASSERT_TRUE(paint::shrinkSelection(t, flags));
  EXPECT_EQ(flags, paint::selectionOf(t, p.vertexCount(), {6})) << "shrinking undoes one grow of a single point";
  ASSERT_TRUE(paint::shrinkSelection(t, flags));
  EXPECT_EQ(std::count(flags.begin(), flags.end(), 1), 0);
  EXPECT_FALSE(paint::shrinkSelection(t, flags));
}

TEST(Selection, ByInfluenceAndItsSummary) {
  Primitive p = strip(6);
  // Vertex 0 half and half.
  paint::Influences half;
  half.push_back({0, 0.5f});
  half.push_back({1, 0.5f});
  paint::write(p, 0, half);
  const auto byOne = paint::selectByInfluence(p, 1, 0.4f);
  EXPECT_TRUE(byOne[0]);
  EXPECT_FALSE(byOne[2]);
  EXPECT_TRUE(byOne[6 * 2]);
  std::vector<char> chosen(p.vertexCount(), 0);
  chosen[0] = chosen[2] = 1;  // one half-and-half, one all joint 0
  const auto summary = paint::summarizeInfluences(p, chosen);
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[0].joint, 0);
  EXPECT_FLOAT_EQ(summary[0].average, 0.75f);
  EXPECT_FLOAT_EQ(summary[0].min, 0.5f);
  EXPECT_FLOAT_EQ(summary[0].max, 1.0f);
  EXPECT_EQ(summary[1].joint, 1);
  EXPECT_FLOAT_EQ(summary[1].average, 0.25f);
  EXPECT_FLOAT_EQ(summary[1].min, 0.0f) << "vertex 2 has no weight for joint 1";
}

}  // namespace
}  // namespace skin
