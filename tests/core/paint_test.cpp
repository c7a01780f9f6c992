// Weight painting as pure functions: normalisation rules, locks, influence limits, pruning,
// brushes touching only their footprint, smoothing that converges, welding, mirroring.
#include <gtest/gtest.h>

#include <random>

#include "common/compare.h"
#include "core/paint/brush.h"
#include "core/paint/mesh_ops.h"
#include "core/paint/mirror.h"
#include "core/rig/generate.h"
#include "core/rig/pose.h"
#include "core/skinning/skin_model.h"

namespace skin {
namespace {

using paint::Influences;
using paint::Rules;

Primitive& candyPrimitive(Model& m) { return m.meshes[0].primitives[0]; }

TEST(Influences, ReadWriteAndGrowSlots) {
  Model m = makeCandyWrapperRig();
  Primitive& p = candyPrimitive(m);
  ASSERT_EQ(p.influences, 4);
  Influences l = paint::read(p, 0);
  EXPECT_NEAR(paint::sum(l), 1.0f, 1e-6f);
  Influences six;
  for (uint16_t j = 0; j < 6; ++j) six.push_back({j, 1.0f / 6.0f});
  paint::write(p, 5, six);
  EXPECT_EQ(p.influences, 8);  // grew to the next multiple of 4, the others kept
  EXPECT_EQ(paint::read(p, 0), l);
  EXPECT_EQ(paint::read(p, 5).size(), 6u);
  paint::write(p, 7, {});  // nothing left: follows the root, as on import
  EXPECT_EQ(p.joints[7 * 8], kFollowRoot);
  EXPECT_TRUE(paint::read(p, 7).empty());
}

TEST(Influences, AutoNormalizeKeepsTheSumAndLocksHold) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int trial = 0; trial < 500; ++trial) {
    Influences l;
    float s = 0;
    const int n = 1 + trial % 6;
    for (int j = 0; j < n; ++j) {
      l.push_back({static_cast<uint16_t>(j * 3), 0.05f + u(rng)});
      s += l.back().weight;
    }
    for (auto& i : l) i.weight /= s;
    Rules r;
    r.maxInfluences = 8;
    if (n > 2) r.locked = {3};
    const float lockedBefore = paint::weightOf(l, 3);
    const uint16_t joint = static_cast<uint16_t>((trial % 9) * 3);
    paint::setWeight(l, joint, u(rng), r);
    EXPECT_NEAR(paint::sum(l), 1.0f, 1e-5f) << trial;
    if (n > 2) {
      EXPECT_FLOAT_EQ(paint::weightOf(l, 3), lockedBefore) << trial;
    }
    for (const auto& i : l) EXPECT_GE(i.weight, 0.0f);
  }
}

TEST(Influences, WithNobodyToTakeTheRestTheWeightStays) {
  Rules r;
  Influences l{{2, 1.0f}};
  paint::setWeight(l, 2, 0.3f, r);  // Blender: a lone influence cannot go below 1
  EXPECT_FLOAT_EQ(paint::weightOf(l, 2), 1.0f);
  paint::setWeight(l, 5, 0.25f, r);  // a new joint: the old one gives way
  EXPECT_FLOAT_EQ(paint::weightOf(l, 5), 0.25f);
  EXPECT_FLOAT_EQ(paint::weightOf(l, 2), 0.75f);
  r.locked = {2};
  paint::setWeight(l, 2, 0.0f, r);  // locked: unchanged
  EXPECT_FLOAT_EQ(paint::weightOf(l, 2), 0.75f);
  paint::setWeight(l, 5, 1.0f, r);  // may take only what the lock leaves
  EXPECT_FLOAT_EQ(paint::weightOf(l, 5), 0.25f);
}

TEST(Influences, SubtractingAnAbsentJointChangesNothingAndThePaintedJointIsNeverPruned) {
  Rules r;
  r.maxInfluences = 4;
  Influences none;
  paint::setWeight(none, 3, 0.0f, r);  // an unweighted vertex under Subtract or Fill 0 stays so
  EXPECT_TRUE(none.empty());
  Influences full{{0, 0.4f}, {1, 0.3f}, {2, 0.2f}, {3, 0.1f}};
  paint::setWeight(full, 7, 0.05f, r);  // a small dab of a fifth joint at the brush's rim
  EXPECT_FLOAT_EQ(paint::weightOf(full, 7), 0.05f);
  EXPECT_EQ(full.size(), 4u);  // the smallest other joint made room
  EXPECT_NEAR(paint::sum(full), 1.0f, 1e-6f);
}

TEST(Influences, LimitAndPrune) {
  Rules r;
  Influences l{{0, 0.4f}, {1, 0.3f}, {2, 0.15f}, {3, 0.1f}, {4, 0.05f}};
  Influences a = l;
  paint::limit(a, 3, r);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_NEAR(paint::sum(a), 1.0f, 1e-6f);
  EXPECT_NEAR(paint::weightOf(a, 0), 0.4f / 0.85f, 1e-6f);
  r.locked = {4};
  Influences b = l;
  paint::limit(b, 2, r);  // the locked one stays even though it is the smallest
  EXPECT_EQ(b.size(), 2u);
  EXPECT_FLOAT_EQ(paint::weightOf(b, 4), 0.05f);
  EXPECT_NEAR(paint::sum(b), 1.0f, 1e-6f);
  r.locked.clear();
  Influences c = l;
  paint::prune(c, 0.12f, r);
  EXPECT_EQ(c.size(), 3u);
  EXPECT_NEAR(paint::sum(c), 1.0f, 1e-6f);
  Influences d{{0, 1.0f / 3.0f}, {1, 2.0f / 3.0f}};
  paint::prune(d, 0.9f, r);  // never leaves a vertex without weight: the largest stays
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].joint, 1);
  EXPECT_NEAR(d[0].weight, 1.0f, 1e-6f);
}

TEST(Topology, WeldsSeamsAndFindsNeighbours) {
  Primitive p;
  // Two triangles sharing an edge, but with the shared vertices duplicated (a UV seam).
  p.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  p.indices = {0, 1, 2, 3, 5, 4};
  const auto t = paint::buildTopology(p);
  EXPECT_EQ(t.points(), 4u);
  EXPECT_EQ(t.weld[1], t.weld[3]);
  EXPECT_EQ(t.weld[2], t.weld[4]);
  EXPECT_EQ(t.neighbours[t.weld[0]].size(), 2u);
  EXPECT_EQ(t.neighbours[t.weld[1]].size(), 3u);
  EXPECT_EQ(paint::island(t, 0).size(), 4u);
}

TEST(Brush, FalloffShapes) {
  using paint::Falloff;
  EXPECT_FLOAT_EQ(paint::falloff(0.0f, Falloff::Smooth), 1.0f);
  EXPECT_FLOAT_EQ(paint::falloff(0.5f, Falloff::Smooth), 0.5f);
  EXPECT_FLOAT_EQ(paint::falloff(1.0f, Falloff::Smooth), 0.0f);
  EXPECT_FLOAT_EQ(paint::falloff(0.25f, Falloff::Linear), 0.75f);
  EXPECT_FLOAT_EQ(paint::falloff(0.99f, Falloff::Constant), 1.0f);
  EXPECT_FLOAT_EQ(paint::falloff(1.01f, Falloff::Constant), 0.0f);
}

TEST(Brush, ADabChangesOnlyItsFootprintAndKeepsSumsAtOne) {
  Model m = makeCandyWrapperRig();
  Primitive& p = candyPrimitive(m);
  const auto t = paint::buildTopology(p);
  const Pose rest = restPose(m);
  const auto draws = skinnedDraws(m);
  const auto posed = deformDraws(m, draws, rest, {Method::Lbs, Kernel::Reference, 0})[0].positions;
  const glm::vec3 center(0.3f, 0.25f, 0.0f);  // on the Base half, on the surface
  paint::Brush b;
  b.mode = paint::BrushMode::Add;
  b.strength = 0.8f;
  const auto fp = paint::footprint(t, posed, center, 0.2f, b);
  ASSERT_FALSE(fp.points.empty());
  const auto changes = paint::applyBrush(p, t, fp, b, 1 /* Tip */, Rules{});
  ASSERT_FALSE(changes.empty());
  for (const auto& c : changes) {
    EXPECT_LT(glm::length(posed[c.vertex] - center), 0.2f);
    EXPECT_NEAR(paint::sum(c.after), 1.0f, 1e-5f);
    EXPECT_GT(paint::weightOf(c.after, 1), paint::weightOf(c.before, 1));
  }
  const Primitive before = p;
  paint::applyChanges(p, changes);
  paint::applyChanges(p, changes, true);  // undo restores every influence (slot order may differ)
  for (size_t v = 0; v < p.vertexCount(); ++v) EXPECT_EQ(paint::read(p, v), paint::read(before, v)) << v;
}

TEST(Brush, TheConnectedFootprintStaysOnTheSurfaceUnderTheCursor) {
  // Two parallel strips 0.1 apart (a finger beside a finger): a sphere of 0.3 reaches both, the
  // connected footprint only the one the seed is on.
  Primitive p;
  for (int s = 0; s < 2; ++s)
    for (int i = 0; i < 10; ++i) {
      p.positions.push_back({0.05f * i, 0.0f, 0.1f * s});
      p.positions.push_back({0.05f * i, 0.05f, 0.1f * s});
    }
  for (int s = 0; s < 2; ++s)
    for (uint32_t i = 0; i < 9; ++i) {
      const uint32_t a = s * 20 + 2 * i;
      p.indices.insert(p.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    }
  const auto t = paint::buildTopology(p);
  paint::Brush b;
  const glm::vec3 c(0.2f, 0.0f, 0.0f);
  EXPECT_EQ(paint::footprint(t, p.positions, c, 0.3f, b).points.size(), 40u);  // both strips, whole
  const auto fp = paint::connectedFootprint(t, p.positions, t.weld[8], c, 0.3f, b);
  ASSERT_FALSE(fp.points.empty());
  EXPECT_EQ(fp.points.size(), 20u);
  for (uint32_t q : fp.points) EXPECT_FLOAT_EQ(p.positions[t.members[q][0]].z, 0.0f);
  EXPECT_TRUE(std::is_sorted(fp.points.begin(), fp.points.end()));
}

TEST(Brush, SmoothingConvergesTowardItsNeighbours) {
  Model m = makeCandyWrapperRig();
  Primitive& p = candyPrimitive(m);
  const auto t = paint::buildTopology(p);
  // A hard step: Tip weight 1 for x > 1, else 0. Smoothing must soften it and keep sums at 1.
  for (size_t v = 0; v < p.vertexCount(); ++v)
    paint::write(p, v, p.positions[v].x > 1.0f ? Influences{{1, 1.0f}} : Influences{{0, 1.0f}});
  auto jump = [&] {  // the largest weight difference across an edge
    test::Worst worst;
    for (uint32_t a = 0; a < t.points(); ++a)
      for (uint32_t b : t.neighbours[a])
        worst.add(std::abs(paint::weightOf(paint::read(p, t.members[a][0]), 1) -
                           paint::weightOf(paint::read(p, t.members[b][0]), 1)));
    return static_cast<float>(worst.value());
  };
  const float before = jump();
  EXPECT_FLOAT_EQ(before, 1.0f);
  float last = before;
  for (int round = 0; round < 3; ++round) {
    paint::applyChanges(p, paint::smoothAll(p, t, 4, Rules{}));
    const float now = jump();
    EXPECT_LT(now, last);
    last = now;
  }
  EXPECT_LT(last, 0.35f);
  for (size_t v = 0; v < p.vertexCount(); ++v) EXPECT_NEAR(paint::sum(paint::read(p, v)), 1.0f, 1e-5f);
}

TEST(Brush, FloodFillAndWholeMeshOperations) {
  Model m = makeCandyWrapperRig();
  Primitive& p = candyPrimitive(m);
  const auto t = paint::buildTopology(p);
  Rules r;
  paint::applyChanges(p, paint::floodFill(p, t, {}, 1, 1.0f, r));
  for (size_t v = 0; v < p.vertexCount(); ++v) EXPECT_FLOAT_EQ(paint::weightOf(paint::read(p, v), 1), 1.0f);
  EXPECT_TRUE(paint::normalizeAll(p, r).empty());  // already normalised: nothing to change
  Model m2 = makeEightInfluenceRig();
  Primitive& e = m2.meshes[0].primitives[0];
  paint::applyChanges(e, paint::limitAll(e, 4, r));
  for (size_t v = 0; v < e.vertexCount(); ++v) {
    EXPECT_LE(paint::read(e, v).size(), 4u);
    EXPECT_NEAR(paint::sum(paint::read(e, v)), 1.0f, 1e-5f);
  }
  paint::applyChanges(e, paint::pruneAll(e, 0.2f, r));
  for (size_t v = 0; v < e.vertexCount(); ++v)
    for (const auto& i : paint::read(e, v)) EXPECT_GE(i.weight, 0.2f - 1e-6f);
}

TEST(Mirror, NamesPair) {
  EXPECT_EQ(paint::mirroredName("LeftArm"), "RightArm");
  EXPECT_EQ(paint::mirroredName("mixamorig:RightHand"), "mixamorig:LeftHand");
  EXPECT_EQ(paint::mirroredName("hand.L"), "hand.R");
  EXPECT_EQ(paint::mirroredName("leg_r"), "leg_l");
  EXPECT_EQ(paint::mirroredName("L_foot"), "R_foot");
  EXPECT_EQ(paint::mirroredName("Skeleton_arm_joint_L__3_"), "Skeleton_arm_joint_R__3_");  // a side token inside
  EXPECT_EQ(paint::mirroredName("leg_joint_L_1"), "leg_joint_R_1");
  EXPECT_EQ(paint::mirroredName("Spine"), "");
}

TEST(Mirror, PointsPairAcrossThePlane) {
  Primitive p;
  p.positions = {{-1, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.5f, 2, 0}};
  p.indices = {0, 1, 2, 1, 3, 2};
  const auto t = paint::buildTopology(p);
  const auto mirror = paint::mirrorPoints(p, t, 0, 1e-4f);
  EXPECT_EQ(mirror[t.weld[0]], t.weld[1]);
  EXPECT_EQ(mirror[t.weld[1]], t.weld[0]);
  EXPECT_EQ(mirror[t.weld[2]], t.weld[2]);  // on the plane: itself
  EXPECT_EQ(mirror[t.weld[3]], paint::kNoMirror);
}

}  // namespace
}  // namespace skin
