// Dragging joints: rays under the cursor, swept angles, rotate gestures that turn the joint the
// way the cursor goes, and IK drags that bring the effector under the cursor.
#include <gtest/gtest.h>

#include "app/joint_drag.h"
#include "core/rig/generate.h"
#include "render/camera.h"

namespace skin {
namespace {

render::Camera frontCamera() {
  render::Camera c;
  c.target = {0, 0, 0};
  c.yawDegrees = 0;  // from +z, looking along -z
  c.pitchDegrees = 0;
  c.distance = 5;
  return c;
}

int nodeNamed(const Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(JointDrag, RayAndProjectionAgree) {
  const render::Camera c = frontCamera();
  const glm::vec2 size(800, 600);
  const glm::vec3 p(0.4f, -0.3f, 0.2f);
  const glm::vec2 px = app::projectToPixel(c, size, p);
  const app::Ray r = app::cursorRay(c, size, px);
  // The point lies on the ray through its own pixel.
  const glm::vec3 toP = p - r.origin;
  EXPECT_LT(glm::length(toP - r.direction * glm::dot(toP, r.direction)), 1e-4f);
  EXPECT_LT(glm::length(app::cursorOnViewPlane(c, size, px, p) - p), 1e-4f);
  // The centre of the viewport looks at the target.
  EXPECT_NEAR(app::projectToPixel(c, size, c.target).x, 400.0f, 1e-3f);
  EXPECT_NEAR(app::projectToPixel(c, size, c.target).y, 300.0f, 1e-3f);
}

TEST(JointDrag, SweptAngleIsCounterClockwiseOnScreen) {
  const glm::vec2 center(100, 100);
  // From the right of the centre to above it (y down): a quarter turn counter-clockwise.
  EXPECT_NEAR(app::sweptAngle(center, {150, 100}, {100, 50}), glm::radians(90.0f), 1e-5f);
  EXPECT_NEAR(app::sweptAngle(center, {150, 100}, {100, 150}), glm::radians(-90.0f), 1e-5f);
  EXPECT_EQ(app::sweptAngle(center, center, {120, 100}), 0.0f);  // no lever, no angle
}

TEST(JointDrag, RotateInWorldKeepsTheParentFrame) {
  const glm::quat parent = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
  const glm::quat local = glm::angleAxis(glm::radians(30.0f), glm::vec3(1, 0, 0));
  const glm::quat delta = glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1));
  const glm::quat next = app::rotateInWorld(parent, local, delta);
  const glm::quat worldBefore = parent * local, worldAfter = parent * next;
  const glm::quat expected = delta * worldBefore;
  EXPECT_NEAR(std::abs(glm::dot(worldAfter, expected)), 1.0f, 1e-5f);
}

TEST(JointDrag, RingDragTurnsAboutTheViewAxisByTheSweptAngle) {
  const Model m = makeCandyWrapperRig();
  const int tip = nodeNamed(m, "Tip");
  ASSERT_GE(tip, 0);
  const Pose rest = restPose(m);
  const render::Camera c = frontCamera();
  const glm::vec2 size(800, 600);
  const glm::vec3 joint(worldTransforms(m, rest)[tip][3]);
  const glm::vec2 center = app::projectToPixel(c, size, joint);
  // Start on the ring to the right, sweep a quarter turn counter-clockwise (to the top).
  app::RotateGesture g(m, rest, tip, c, size, center + glm::vec2(70, 0));
  Pose p = rest;
  for (int k = 1; k <= 9; ++k) {
    const float a = glm::radians(10.0f * k);
    p = g.update(center + 70.0f * glm::vec2(std::cos(a), -std::sin(a)), app::RotateMode::View);
  }
  EXPECT_NEAR(g.angleDegrees(), 90.0f, 0.1f);
  // About the line of sight through the joint (what turns on screen without moving): the tip's
  // world rotation gained 90 degrees about it.
  const glm::vec3 axis = glm::normalize(c.eye() - joint);
  const glm::quat world = decompose(worldTransforms(m, p)[tip]).rotation;
  const glm::quat restWorld = decompose(worldTransforms(m, rest)[tip]).rotation;
  const glm::quat gained = world * glm::inverse(restWorld);
  EXPECT_NEAR(std::abs(glm::dot(gained, glm::angleAxis(glm::radians(90.0f), axis))), 1.0f, 1e-5f);
  // Only the dragged joint changed, and the start pose is kept for cancel and undo.
  EXPECT_EQ(g.startPose().local[tip], rest.local[tip]);
  for (size_t n = 0; n < m.nodes.size(); ++n) {
    if (static_cast<int>(n) == tip) continue;
    EXPECT_EQ(p.local[n], rest.local[n]);
  }
}

TEST(JointDrag, AxisModeTurnsAboutTheJointsOwnAxis) {
  const Model m = makeCandyWrapperRig();
  const int tip = nodeNamed(m, "Tip");
  const Pose rest = restPose(m);
  render::Camera c = frontCamera();
  c.yawDegrees = 90;  // from +x: the joint's x axis points at the viewer
  const glm::vec2 size(800, 600);
  const glm::vec2 center = app::projectToPixel(c, size, glm::vec3(worldTransforms(m, rest)[tip][3]));
  app::RotateGesture g(m, rest, tip, c, size, center + glm::vec2(0, -70));
  const Pose p = g.update(center + glm::vec2(-70, 0), app::RotateMode::AxisX);
  const glm::quat local = p.local[tip].rotation * glm::inverse(rest.local[tip].rotation);
  const glm::vec3 axis = glm::axis(local);
  EXPECT_NEAR(std::abs(axis.x), 1.0f, 1e-4f);  // the candy-wrapper twist
  EXPECT_NEAR(glm::degrees(glm::angle(local)), 90.0f, 0.1f);
}

TEST(JointDrag, TrackballFollowsTheDragDirection) {
  const Model m = makeCandyWrapperRig();
  const int tip = nodeNamed(m, "Tip");
  const Pose rest = restPose(m);
  const render::Camera c = frontCamera();
  const glm::vec2 size(800, 600);
  const glm::vec2 center = app::projectToPixel(c, size, glm::vec3(worldTransforms(m, rest)[tip][3]));
  app::RotateGesture g(m, rest, tip, c, size, center);
  const Pose p = g.update(center + glm::vec2(0, 50), app::RotateMode::Trackball);  // drag down
  // Dragging down tips the front (+z, toward the viewer) downward: about +x by 0.5 rad.
  const glm::quat delta = p.local[tip].rotation * glm::inverse(rest.local[tip].rotation);
  const glm::vec3 front = delta * glm::vec3(0, 0, 1);
  EXPECT_LT(front.y, -0.4f);
  EXPECT_NEAR(glm::angle(delta), 0.5f, 1e-3f);
}

TEST(JointDrag, IkBringsTheEffectorUnderTheCursor) {
  const Model m = makeEightInfluenceRig();
  // The chain's last joint as effector, dragged sideways in front view.
  int effector = -1;
  for (size_t n = 0; n < m.nodes.size(); ++n)
    if (!m.skins.empty() && std::count(m.skins[0].joints.begin(), m.skins[0].joints.end(), static_cast<int>(n)) &&
        m.nodes[n].children.empty())
      effector = static_cast<int>(n);
  ASSERT_GE(effector, 0);
  const Pose rest = restPose(m);
  render::Camera c = frontCamera();
  c.distance = 12;
  const glm::vec2 size(800, 600);
  const glm::vec3 start(worldTransforms(m, rest)[effector][3]);
  const glm::vec2 px = app::projectToPixel(c, size, start);
  app::IkGesture g(m, rest, effector, c, size);
  IkResult r;
  const glm::vec2 cursor = px + glm::vec2(80, 60);
  const Pose p = g.update(m, cursor, 4, &r);
  EXPECT_EQ(r.chainUsed, 4);
  const glm::vec3 reached(worldTransforms(m, p)[effector][3]);
  EXPECT_LT(glm::length(app::projectToPixel(c, size, reached) - cursor), 2.0f);
  // The same cursor gives the same pose: the gesture solves from its start every time.
  const Pose again = g.update(m, cursor, 4);
  for (size_t n = 0; n < p.local.size(); ++n) EXPECT_EQ(p.local[n], again.local[n]);
}

}  // namespace
}  // namespace skin
