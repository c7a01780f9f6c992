// What makes a dab cost its footprint, against the whole-mesh passes it replaces: footprints
// found through the triangle tree, the connected footprint with reused marks, re-skinning only
// the changed vertices, and the draws' resolved joints updated at those vertices alone.
#include <gtest/gtest.h>

#include "core/anim/sample.h"
#include "core/paint/brush.h"
#include "core/paint/influences.h"
#include "core/rig/generate.h"
#include "core/skinning/redeform.h"
#include "core/skinning/skin_model.h"

namespace skin {
namespace {

using paint::Footprint;

Pose twisted(const Model& m, float t) {
  Pose p = restPose(m);
  applyAnimation(m, m.animations[0], t, p);
  return p;
}

void expectSameFootprint(const Footprint& a, const Footprint& b) {
  ASSERT_EQ(a.points, b.points);
  ASSERT_EQ(a.factor.size(), b.factor.size());
  for (size_t i = 0; i < a.factor.size(); ++i) EXPECT_EQ(a.factor[i], b.factor[i]) << i;
}

TEST(DabLocality, TheTreeFindsTheSameFootprintAsMeasuringEveryPoint) {
  Model m = makeCandyWrapperRig();
  Primitive& prim = m.meshes[0].primitives[0];
  // A vertex on no triangle (files have them): the tree cannot hold it, the loose list must.
  prim.positions.push_back({1.0f, 0.0f, 0.0f});  // on the axis, inside
  prim.normals.push_back({0, 1, 0});
  prim.joints.insert(prim.joints.end(), {0, 1, 0, 0});
  prim.weights.insert(prim.weights.end(), {0.5f, 0.5f, 0, 0});
  const auto draws = skinnedDraws(m);
  const auto posed = deformDraws(m, draws, twisted(m, 1.2f), {Method::Lbs, Kernel::Fast, 1})[0].positions;
  const Topology topo = weldTopology(prim);
  const auto indices = prim.triangles();
  const TriangleBvh bvh = TriangleBvh::fromIndexList(posed, indices);
  const auto loose = paint::loosePoints(topo, indices);
  ASSERT_EQ(loose.size(), 1u);
  paint::VisitMarks marks;
  const paint::PointLocator locator{{{&bvh, 0}}, &loose, &marks};
  paint::Brush brush;
  int nonEmpty = 0;
  for (const glm::vec3 c : {glm::vec3(1.0f, 0.25f, 0.0f), glm::vec3(1.0f, 0.05f, 0.0f), glm::vec3(0.3f, 0.0f, 0.25f), glm::vec3(1.7f, -0.2f, 0.1f),
                            glm::vec3(5.0f, 5.0f, 5.0f)})
    for (float r : {0.05f, 0.2f, 0.6f, 3.0f}) {
      const Footprint brute = paint::footprint(topo, posed, c, r, brush);
      expectSameFootprint(paint::footprint(topo, posed, c, r, brush, &locator), brute);
      nonEmpty += !brute.points.empty();
    }
  EXPECT_GT(nonEmpty, 8);
}

TEST(DabLocality, ReusedMarksGiveTheSameConnectedFootprint) {
  Model m = makeCandyWrapperRig();
  const Primitive& prim = m.meshes[0].primitives[0];
  const Topology topo = weldTopology(prim);
  paint::VisitMarks marks;
  paint::Brush brush;
  for (uint32_t seed : {0u, 100u, 700u, 100u})
    for (float r : {0.1f, 0.4f}) {
      const glm::vec3 c = prim.positions[topo.members[seed][0]];
      const Footprint fresh = paint::connectedFootprint(topo, prim.positions, seed, c, r, brush);
      ASSERT_FALSE(fresh.points.empty());
      expectSameFootprint(paint::connectedFootprint(topo, prim.positions, seed, c, r, brush, &marks), fresh);
    }
}

// Changes the weights of every third vertex in [first, last) toward joint 1.
std::vector<uint32_t> repaint(Primitive& prim, uint32_t first, uint32_t last) {
  std::vector<uint32_t> changed;
  for (uint32_t v = first; v < last; v += 3) {
    prim.weights[4 * v] = 0.3f;
    prim.weights[4 * v + 1] = 0.7f;
    prim.joints[4 * v] = 0;
    prim.joints[4 * v + 1] = 1;
    changed.push_back(v);
  }
  return changed;
}

TEST(DabLocality, ReskinningTheChangedVerticesGivesWhatTheWholePassGives) {
  for (Method method : {Method::Lbs, Method::Dqs}) {
    Model m = makeCandyWrapperRig();
    Primitive& prim = m.meshes[0].primitives[0];
    // Tangents and an active morph target go through the same per-vertex path.
    prim.tangents.assign(prim.vertexCount(), glm::vec4(0, 0, 1, 1));
    MorphTarget bulge;
    for (const auto& p : prim.positions) bulge.positions.push_back(glm::vec3(0, 0.1f * p.x, 0));
    bulge.normals.assign(prim.vertexCount(), glm::vec3(0.1f, 0, 0));
    prim.targets.push_back(bulge);
    Pose pose = twisted(m, 1.5f);
    const auto draws = skinnedDraws(m);
    pose.morphWeights[draws[0].node] = {0.6f};
    const DeformOptions options{method, Kernel::Fast, 1};
    DeformedPrimitive partial = deformDraws(m, draws, pose, options)[0];
    const DeformedPrimitive before = partial;
    const auto changed = repaint(prim, 200, 500);
    ASSERT_TRUE(canRedeformVertices(m, draws[0], pose, method));
    ASSERT_TRUE(redeformVertices(m, draws, 0, pose, options, changed, partial));
    const DeformedPrimitive whole = deformDraws(m, draws, pose, options)[0];
    size_t moved = 0;
    for (size_t v = 0; v < whole.positions.size(); ++v) {
      EXPECT_EQ(partial.positions[v], whole.positions[v]) << method.id() << " " << v;
      EXPECT_EQ(partial.normals[v], whole.normals[v]) << method.id() << " " << v;
      EXPECT_EQ(partial.tangents[v], whole.tangents[v]) << method.id() << " " << v;
      moved += partial.positions[v] != before.positions[v];
    }
    EXPECT_GT(moved, 50u);  // the weights did move them: the comparison is not of two unchanged meshes
  }
}

TEST(DabLocality, MethodsThatNeedTheWholeMeshAreNotReskinnedInPart) {
  Model m = makeCandyWrapperRig();
  const auto draws = skinnedDraws(m);
  const Pose pose = twisted(m, 1.0f);
  int refused = 0;
  for (Method method : skinningMethods()) {
    const bool whole = method->precompute || method->gpuDrawsCpuResult;
    EXPECT_EQ(canRedeformVertices(m, draws[0], pose, method), !whole) << method.id();
    DeformedPrimitive out = deformDraws(m, draws, pose, {method, Kernel::Fast, 1})[0];
    if (whole) {
      EXPECT_FALSE(redeformVertices(m, draws, 0, pose, {method, Kernel::Fast, 1}, {1, 2, 3}, out)) << method.id();
      ++refused;
    }
  }
  EXPECT_GE(refused, 2);  // centres of rotation and delta mush at least
}

TEST(DabLocality, ResolvedJointsFollowTheChangedVertices) {
  Model m = makeCandyWrapperRig();
  Primitive& prim = m.meshes[0].primitives[0];
  std::vector<SkinnedDraw> draws = skinnedDraws(m);
  ASSERT_TRUE(draws[0].resolvedJoints.empty());
  // Two vertices lose every weight (they follow the root now), then one gets weights back.
  paint::write(prim, 10, {});
  paint::write(prim, 20, {});
  updateDrawJoints(m, draws, 0, 0, {10, 20});
  EXPECT_EQ(draws[0].resolvedJoints, skinnedDraws(m)[0].resolvedJoints);
  paint::write(prim, 10, {{1, 1.0f}});
  updateDrawJoints(m, draws, 0, 0, {10});
  EXPECT_EQ(draws[0].resolvedJoints, skinnedDraws(m)[0].resolvedJoints);
  // The slots grew to 8: the draw is resolved anew at the new layout.
  paint::growSlots(prim, 8);
  ASSERT_EQ(prim.influences, 8);
  updateDrawJoints(m, draws, 0, 0, {30});
  EXPECT_EQ(draws[0].resolvedJoints, skinnedDraws(m)[0].resolvedJoints);
}

}  // namespace
}  // namespace skin
