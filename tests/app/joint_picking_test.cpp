// Clicking a joint in the viewport picks it, preferring the nearer of two overlapping joints.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "app/joint_picking.h"

namespace skin {
namespace {

TEST(JointPicking, NearestOnScreenWithinTheRadius) {
  const glm::mat4 vp = glm::perspective(glm::radians(45.0f), 1.0f, 0.1f, 100.0f) *
                       glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  auto joints = app::projectJoints({10, 11, 12}, {{0, 0, 0}, {1, 0, 0}, {0, 0, -3}}, vp, {400, 400});
  EXPECT_NEAR(joints[0].pixel.x, 200.0f, 1e-3f);
  EXPECT_NEAR(joints[0].pixel.y, 200.0f, 1e-3f);
  EXPECT_EQ(app::pickJoint(joints, {203, 198}), 10);  // joint 12 projects here too, but is farther
  EXPECT_EQ(app::pickJoint(joints, {joints[1].pixel.x - 4, joints[1].pixel.y}), 11);
  EXPECT_EQ(app::pickJoint(joints, {20, 20}), -1);
  // Behind the camera: never picked.
  auto behind = app::projectJoints({7}, {{0, 0, 10}}, vp, {400, 400});
  EXPECT_FALSE(behind[0].visible);
  EXPECT_EQ(app::pickJoint(behind, {200, 200}, 1000), -1);
}

}  // namespace
}  // namespace skin
