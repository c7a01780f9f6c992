// Painting a node's primitives as one surface in the viewer (app/paint_groups.h): on the gloved
// arm, whose sleeve and glove are two primitives seamed at x = 1.25, a stroke across the seam
// paints both as the uncut cylinder would be painted, with one weight at the seam's copies.
#include <gtest/gtest.h>

#include "app/paint_groups.h"
#include "app/viewer_state.h"
#include "core/rig/generate.h"

namespace skin {
namespace {

struct SeamPainting : ::testing::Test {
  void SetUp() override {
    app::LoadedModel l;
    l.model = makeGlovedArmRig();
    l.displayName = "gloved_arm.glb";
    app::adoptModel(s, std::move(l), "");
    app::setAnimation(s, -1);
    s.paintMode = true;
    app::select(s, app::findNode(s, "Tip"));
    cam.target = {1.25f, 0, 0};
    cam.yawDegrees = 0;
    cam.pitchDegrees = 0;
    cam.distance = 3;
  }
  // The pick at world x on the side facing the camera.
  RayHit pickAt(float x) {
    const glm::mat4 vp = cam.projection(size.x / size.y) * cam.view();
    const glm::vec4 c = vp * glm::vec4(x, 0.03f, 0.248f, 1);  // off the ring of vertices at y = 0
    const glm::vec2 px((c.x / c.w * 0.5f + 0.5f) * size.x, (0.5f - c.y / c.w * 0.5f) * size.y);
    return s.painter->pick(s, cam, size, px);
  }
  const Primitive& part(int i) { return s.doc.model.meshes[0].primitives[i]; }
  float base(int p, uint32_t v) { return paint::weightOf(paint::read(part(p), v), 0); }

  app::ViewerState s;
  render::Camera cam;
  glm::vec2 size{800, 600};
};

TEST_F(SeamPainting, TheNodesPrimitivesAreOneSurface) {
  const auto& groups = s.painter->groups(s);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].draws.size(), 2u);
}

TEST_F(SeamPainting, AStrokeAcrossTheSeamPaintsBothAndKeepsTheSeamWhole) {
  // Base onto the glove, where Tip alone weighs 1 past x = 1.4 (a Subtract of Tip there would
  // find no other joint to give the weight to, and leave it, as Blender does).
  app::select(s, app::findNode(s, "Base"));
  s.paint.brush.mode = paint::BrushMode::Add;
  s.paint.brush.strength = 0.7f;
  const std::vector<Primitive> before = s.doc.model.meshes[0].primitives;
  for (int k = 0; k <= 10; ++k) {
    const float x = 1.0f + 0.06f * static_cast<float>(k);  // 1.24, then 1.30: either side of the seam
    const RayHit hit = pickAt(x);
    ASSERT_TRUE(hit.hit) << x;
    EXPECT_EQ(hit.part, x < 1.25f ? 0 : 1) << x;
    EXPECT_GT(s.painter->dab(s, hit, 0.1f, cam.eye()), 0u) << x;
  }
  s.painter->endStroke(s);
  // Inside each part, away from the seam, Base's weight went up.
  size_t sleeve = 0, glove = 0;
  for (int p = 0; p < 2; ++p)
    for (uint32_t v = 0; v < part(p).vertexCount(); ++v) {
      const float x = part(p).positions[v].x;
      const bool higher = base(p, v) > paint::weightOf(paint::read(before[p], v), 0) + 0.05f;
      if (higher && p == 0 && x < 1.2f) ++sleeve;
      if (higher && p == 1 && x > 1.45f) ++glove;
    }
  EXPECT_GT(sleeve, 10u);
  EXPECT_GT(glove, 10u);
  // The seam's copies weigh the same in both parts.
  const auto& group = s.painter->groups(s)[0];
  const auto& topo = s.painter->topology(s.doc.model, group);
  const paint::Parts parts = app::partsOf(s.doc.model, group);
  size_t shared = 0;
  for (const auto& members : topo.members) {
    if (parts.local(members.front()).first == parts.local(members.back()).first) continue;
    ++shared;
    for (uint32_t m : members) EXPECT_EQ(parts.read(m), parts.read(members[0]));
  }
  EXPECT_EQ(shared, 48u);
  EXPECT_EQ(s.history.undoLabel(), "Add Base");
}

}  // namespace
}  // namespace skin
