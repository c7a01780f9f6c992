// The viewport camera: orbit, pan that keeps the grabbed point under the cursor, zoom, frame.
#include <gtest/gtest.h>

#include <cmath>

#include "app/orbit_controller.h"

namespace skin {
namespace {

glm::vec2 project(const render::Camera& c, glm::vec3 p, glm::vec2 viewport) {
  glm::vec4 clip = c.projection(viewport.x / viewport.y) * c.view() * glm::vec4(p, 1);
  glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {(ndc.x * 0.5f + 0.5f) * viewport.x, (0.5f - ndc.y * 0.5f) * viewport.y};  // y down, as the mouse
}

TEST(Orbit, DragTurnsAndPitchIsBounded) {
  app::OrbitController o;
  const float yaw = o.camera().yawDegrees;
  o.orbit({100, 0});
  EXPECT_NEAR(o.camera().yawDegrees, yaw - 40.0f, 1e-4f);
  o.orbit({0, 10000});
  EXPECT_FLOAT_EQ(o.camera().pitchDegrees, 89.0f);
  o.orbit({0, -100000});
  EXPECT_FLOAT_EQ(o.camera().pitchDegrees, -89.0f);
}

TEST(Orbit, PanKeepsThePointUnderTheCursor) {
  app::OrbitController o;
  const glm::vec2 vp(800, 600);
  const glm::vec3 p = o.camera().target;  // a point at the target's depth
  const glm::vec2 before = project(o.camera(), p, vp);
  o.pan({37, -21}, vp);
  const glm::vec2 after = project(o.camera(), p, vp);
  EXPECT_NEAR(after.x - before.x, 37.0f, 0.05f);
  EXPECT_NEAR(after.y - before.y, -21.0f, 0.05f);
}

TEST(Orbit, ZoomStepsAndFrame) {
  app::OrbitController o;
  const float d = o.camera().distance;
  o.zoom(1);
  EXPECT_NEAR(o.camera().distance, d * 0.88f, 1e-5f);
  o.zoom(-1);
  EXPECT_NEAR(o.camera().distance, d, 1e-5f);
  Bounds b;
  b.add({-1, 0, -1});
  b.add({1, 4, 1});
  o.frame(b, 4.0f / 3.0f);
  EXPECT_LT(glm::length(o.camera().target - glm::vec3(0, 2, 0)), 1e-5f);
  for (int k = 0; k < 8; ++k) {
    glm::vec3 corner((k & 1) ? 1 : -1, (k & 2) ? 4 : 0, (k & 4) ? 1 : -1);
    glm::vec2 s = project(o.camera(), corner, {800, 600});
    EXPECT_GE(s.x, 0);
    EXPECT_LE(s.x, 800);
    EXPECT_GE(s.y, 0);
    EXPECT_LE(s.y, 600);
  }
}

TEST(Orbit, ZoomTowardTheCursorKeepsThePointUnderIt) {
  app::OrbitController o;
  const glm::vec2 vp(800, 600), cursor(620, 170);
  // The point under the cursor at the target's depth.
  const render::Camera& c = o.camera();
  const glm::vec3 eye = c.eye(), forward = glm::normalize(c.target - eye);
  const glm::mat4 inv = glm::inverse(c.projection(vp.x / vp.y) * c.view());
  glm::vec4 far = inv * glm::vec4(2 * cursor.x / vp.x - 1, 1 - 2 * cursor.y / vp.y, 1, 1);
  const glm::vec3 dir = glm::normalize(glm::vec3(far) / far.w - eye);
  const glm::vec3 p = eye + dir * (glm::dot(c.target - eye, forward) / glm::dot(dir, forward));
  ASSERT_NEAR(project(c, p, vp).x, cursor.x, 0.05f);
  const float d = c.distance;
  const float yaw = c.yawDegrees, pitch = c.pitchDegrees;
  for (float steps : {2.0f, 1.0f, -3.0f, 0.5f}) {
    o.zoomToward(steps, cursor, vp);
    const glm::vec2 at = project(o.camera(), p, vp);
    EXPECT_NEAR(at.x, cursor.x, 0.05f);
    EXPECT_NEAR(at.y, cursor.y, 0.05f);
  }
  EXPECT_NEAR(o.camera().distance, d * std::pow(0.88f, 0.5f), 1e-4f);
  EXPECT_FLOAT_EQ(o.camera().yawDegrees, yaw);  // only the distance and the target move
  EXPECT_FLOAT_EQ(o.camera().pitchDegrees, pitch);
  // At the centre it is the plain zoom toward the target.
  app::OrbitController centre;
  centre.zoomToward(1, vp * 0.5f, vp);
  EXPECT_LT(glm::length(centre.camera().target - render::Camera{}.target), 1e-4f);
}

TEST(Orbit, TheOrbitStopsAtTheGroundUnlessAsked) {
  app::OrbitController o;
  o.camera().target = {0, 1, 0};
  o.camera().distance = 4;
  o.camera().pitchDegrees = 10;
  o.orbit({0, -1000}, 0.0f);  // down hard: the eye stops at the ground (y = 0)
  EXPECT_GE(o.camera().eye().y, 0.0f);
  EXPECT_LT(o.camera().eye().y, 0.05f);
  const float stopped = o.camera().pitchDegrees;
  o.orbit({0, 20}, 0.0f);  // up again: free
  EXPECT_GT(o.camera().pitchDegrees, stopped);
  // Without a ground it goes under.
  o.orbit({0, -1000});
  EXPECT_FLOAT_EQ(o.camera().pitchDegrees, -89.0f);
  // A camera already under the ground may come up but not go further down.
  o.orbit({0, -10}, 0.0f);
  EXPECT_FLOAT_EQ(o.camera().pitchDegrees, -89.0f);
  o.orbit({0, 10}, 0.0f);
  EXPECT_FLOAT_EQ(o.camera().pitchDegrees, -85.0f);
}

}  // namespace
}  // namespace skin
