// The viewport camera: orbit, pan that keeps the grabbed point under the cursor, zoom, frame.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace skin
