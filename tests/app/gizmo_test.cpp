// The gizmos' shapes and the drags they start, without a window: every handle's anchor is
// grabbed as that handle; a move along an axis changes the joint's world position along that
// axis only, whatever the parent's rotation and scale; a plane move stays in its plane; scale
// and rotate follow the cursor, snap and take a typed value.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "app/gizmo.h"
#include "app/joint_drag.h"
#include "core/rig/generate.h"

namespace skin {
namespace {

using app::GizmoPart;
using app::GizmoTool;

render::Camera lookingAt(glm::vec3 target) {
  render::Camera c;
  c.target = target;
  c.yawDegrees = 30;
  c.pitchDegrees = 20;
  c.distance = 4;
  return c;
}

const glm::vec2 kSize{800, 600};
const glm::quat kTilted = glm::angleAxis(0.6f, glm::normalize(glm::vec3(1, 2, 0.5f)));

TEST(Gizmo, EveryHandlesAnchorGrabsThatHandle) {
  const render::Camera cam = lookingAt({0, 0, 0});
  for (GizmoTool tool : {GizmoTool::Rotate, GizmoTool::Translate, GizmoTool::Scale})
    for (float scale : {1.0f, 2.0f})
      for (const glm::quat& frame : {glm::quat(1, 0, 0, 0), kTilted}) {
        const auto g = app::gizmoShape(tool, cam, {100, 50}, kSize, {0, 0, 0}, frame, scale);
        int anchors = 0;
        for (int p = 0; p <= static_cast<int>(GizmoPart::ScaleUniform); ++p) {
          const auto part = static_cast<GizmoPart>(p);
          const auto at = app::gizmoAnchor(g, part);
          if (!at) continue;
          ++anchors;
          EXPECT_EQ(app::gizmoPartAt(g, *at), part) << app::gizmoPartName(part) << " at scale " << scale;
        }
        // Rotate: view ring, trackball, three rings; move: three arrows, three planes, free;
        // scale: three boxes and the uniform disc (seen at this angle, no axis is end-on and
        // no plane edge-on; a tilted frame may hide one).
        if (frame == glm::quat(1, 0, 0, 0))
          EXPECT_EQ(anchors, tool == GizmoTool::Rotate ? 5 : tool == GizmoTool::Translate ? 7 : 4);
        else
          EXPECT_GE(anchors, tool == GizmoTool::Rotate ? 5 : tool == GizmoTool::Translate ? 5 : 3);
        EXPECT_EQ(app::gizmoPartAt(g, g.centre + glm::vec2(3 * g.style.radius, 0)), GizmoPart::None);
      }
}

TEST(Gizmo, NamesRoundTrip) {
  for (int p = 0; p <= static_cast<int>(GizmoPart::ScaleUniform); ++p) {
    const auto part = static_cast<GizmoPart>(p);
    EXPECT_EQ(app::gizmoPartNamed(app::gizmoPartName(part)), part);
  }
  EXPECT_FALSE(app::gizmoPartNamed("arrow-w"));
}

TEST(Gizmo, AnAxisSeenEndOnHasNoHandle) {
  render::Camera cam = lookingAt({0, 0, 0});
  cam.yawDegrees = 0;
  cam.pitchDegrees = 0;  // looking along -Z
  const auto g = app::gizmoShape(GizmoTool::Translate, cam, {0, 0}, kSize, {0, 0, 0}, glm::quat(1, 0, 0, 0), 1);
  EXPECT_TRUE(g.axisShown[0]);
  EXPECT_TRUE(g.axisShown[1]);
  EXPECT_FALSE(g.axisShown[2]);
  EXPECT_FALSE(app::gizmoAnchor(g, GizmoPart::ArrowZ));
  EXPECT_TRUE(g.planeShown[2]);   // the XY plane faces the camera
  EXPECT_FALSE(g.planeShown[0]);  // YZ is edge-on
}

// A two-joint chain whose parent is turned and scaled unevenly: moving the child along a world
// or local axis must still move it along exactly that axis.
struct Chain {
  Chain() {
    model = makeCandyWrapperRig();
    pose = restPose(model);
    for (size_t n = 0; n < model.nodes.size(); ++n) {
      if (model.nodes[n].name == "Base") base = static_cast<int>(n);
      if (model.nodes[n].name == "Tip") tip = static_cast<int>(n);
    }
    Trs t = pose.local[base];
    t.rotation = kTilted;
    t.scale = {1.5f, 0.7f, 1.2f};
    setLocal(pose, base, t);
  }
  glm::vec3 position(const Pose& p, int node) const { return glm::vec3(worldTransforms(model, p)[node][3]); }
  glm::quat rotation(const Pose& p, int node) const { return decompose(worldTransforms(model, p)[node]).rotation; }
  Model model;
  Pose pose;
  int base = -1, tip = -1;
};

TEST(TranslateGesture, AnAxisMoveChangesOnlyThatAxis) {
  Chain c;
  const glm::vec3 start = c.position(c.pose, c.tip);
  const render::Camera cam = lookingAt(start);
  const glm::vec2 at = app::projectToPixel(cam, kSize, start);
  for (bool world : {true, false}) {
    const glm::quat frame = world ? glm::quat(1, 0, 0, 0) : c.rotation(c.pose, c.tip);
    for (int axis = 0; axis < 3; ++axis) {
      app::TranslateGesture g(c.model, c.pose, c.tip, cam, kSize, at, app::TranslateConstraint::Axis, axis, frame);
      const Pose moved = g.update(at + glm::vec2(60, -35));
      const glm::vec3 d = c.position(moved, c.tip) - start;
      glm::vec3 e(0.0f);
      e[axis] = 1.0f;
      const glm::vec3 a = glm::mat3_cast(frame) * e;
      EXPECT_GT(glm::length(d), 0.05f) << "axis " << axis;
      EXPECT_LT(glm::length(d - glm::dot(d, a) * a), 1e-4f) << "only along axis " << axis << (world ? " (world)" : " (local)");
      EXPECT_NEAR(glm::length(g.offset() - d), 0.0f, 1e-4f);
    }
  }
}

TEST(TranslateGesture, APlaneMoveStaysInThePlaneAndFollowsTheCursor) {
  Chain c;
  const glm::vec3 start = c.position(c.pose, c.tip);
  const render::Camera cam = lookingAt(start);
  const glm::vec2 at = app::projectToPixel(cam, kSize, start);
  app::TranslateGesture g(c.model, c.pose, c.tip, cam, kSize, at, app::TranslateConstraint::Plane, 1, glm::quat(1, 0, 0, 0));
  const glm::vec2 to = at + glm::vec2(-40, 25);
  const Pose moved = g.update(to);
  const glm::vec3 p = c.position(moved, c.tip);
  EXPECT_NEAR(p.y, start.y, 1e-4f) << "in the world XZ plane";
  EXPECT_LT(glm::length(app::projectToPixel(cam, kSize, p) - to), 0.05f) << "under the cursor";
}

TEST(TranslateGesture, SnapsInGridStepsAndTakesATypedDistance) {
  Chain c;
  const glm::vec3 start = c.position(c.pose, c.tip);
  const render::Camera cam = lookingAt(start);
  const glm::vec2 at = app::projectToPixel(cam, kSize, start);
  app::TranslateGesture g(c.model, c.pose, c.tip, cam, kSize, at, app::TranslateConstraint::Axis, 0, glm::quat(1, 0, 0, 0));
  g.update(at + glm::vec2(77, 0), 0.25f);
  EXPECT_NEAR(std::fmod(std::abs(g.offset().x) + 1e-5f, 0.25f), 0.0f, 1e-4f);
  EXPECT_GT(std::abs(g.offset().x), 0.2f);
  const Pose typed = g.update(at + glm::vec2(77, 0), 0, -0.3f);
  EXPECT_NEAR(c.position(typed, c.tip).x - start.x, -0.3f, 1e-5f);
  EXPECT_NEAR(glm::length(c.position(typed, c.tip) - start), 0.3f, 1e-5f);
}

TEST(ScaleGesture, FollowsTheAxisOnScreenSnapsAndTakesATypedFactor) {
  Chain c;
  const glm::vec3 start = c.position(c.pose, c.tip);
  const render::Camera cam = lookingAt(start);
  const glm::vec2 at = app::projectToPixel(cam, kSize, start);
  app::ScaleGesture uniform(c.model, c.pose, c.tip, cam, kSize, at, -1, 70);
  Pose p = uniform.update(at + glm::vec2(70, 0));
  EXPECT_NEAR(uniform.factor(), 2.0f, 1e-5f);
  EXPECT_EQ(p.local[c.tip].scale, c.pose.local[c.tip].scale * 2.0f);
  p = uniform.update(at + glm::vec2(-500, 0));
  EXPECT_NEAR(uniform.factor(), 0.01f, 1e-6f) << "never through zero";
  app::ScaleGesture alongY(c.model, c.pose, c.tip, cam, kSize, at, 1, 50);
  p = alongY.update(at + glm::vec2(1, 1), 0.1f, std::nullopt);
  EXPECT_NEAR(alongY.factor(), 1.0f, 1e-6f) << "a small motion snaps back to 1";
  p = alongY.update(at, 0, 3.0f);
  EXPECT_FLOAT_EQ(p.local[c.tip].scale.y, 3.0f * c.pose.local[c.tip].scale.y);
  EXPECT_FLOAT_EQ(p.local[c.tip].scale.x, c.pose.local[c.tip].scale.x);
}

TEST(RotateGesture, SnapsToFifteenDegreesAndTakesATypedAngle) {
  Chain c;
  const glm::vec3 start = c.position(c.pose, c.tip);
  const render::Camera cam = lookingAt(start);
  const glm::vec2 centre = app::projectToPixel(cam, kSize, start);
  app::RotateGesture g(c.model, c.pose, c.tip, cam, kSize, centre + glm::vec2(60, 0));
  // About 40 degrees counter-clockwise around the joint.
  const glm::vec2 to = centre + 60.0f * glm::vec2(std::cos(glm::radians(40.0f)), -std::sin(glm::radians(40.0f)));
  g.update(to, app::RotateMode::AxisX, 15.0f);
  EXPECT_NEAR(std::abs(g.angleDegrees()), 45.0f, 1e-3f);
  const Pose typed = g.update(to, app::RotateMode::AxisX, 0, 30.0f);
  EXPECT_NEAR(g.angleDegrees(), 30.0f, 1e-3f);
  // Turned 30 degrees about its own X axis (right-handed), whichever way the axis faces.
  const glm::quat delta = c.rotation(typed, c.tip) * glm::inverse(c.rotation(c.pose, c.tip));
  const glm::vec3 ownX = c.rotation(c.pose, c.tip) * glm::vec3(1, 0, 0);
  EXPECT_NEAR(glm::degrees(glm::angle(delta)), 30.0f, 0.05f);
  EXPECT_GT(glm::dot(glm::axis(delta), ownX), 0.999f);
  g.useWorldAxes(true);
  const Pose world = g.update(to, app::RotateMode::AxisY, 0, 30.0f);
  const glm::quat aboutY = c.rotation(world, c.tip) * glm::inverse(c.rotation(c.pose, c.tip));
  EXPECT_GT(glm::dot(glm::axis(aboutY), glm::vec3(0, 1, 0)), 0.999f);
}

}  // namespace
}  // namespace skin
