// Euler angles for the joint panel: Blender's XYZ order, round trips, gimbal lock.
#include <gtest/gtest.h>

#include "core/math/euler.h"

namespace skin {
namespace {

// Degrees between two rotations; asin of the difference's vector part stays precise near 0.
float angleBetween(const glm::quat& a, const glm::quat& b) {
  const glm::quat d = glm::inverse(glm::normalize(a)) * glm::normalize(b);
  return glm::degrees(2.0f * std::asin(std::min(1.0f, glm::length(glm::vec3(d.x, d.y, d.z)))));
}

TEST(Euler, SingleAxesAndOrder) {
  EXPECT_NEAR(eulerXyzDegrees(glm::angleAxis(glm::radians(30.0f), glm::vec3(1, 0, 0))).x, 30.0f, 1e-3f);
  EXPECT_NEAR(eulerXyzDegrees(glm::angleAxis(glm::radians(-40.0f), glm::vec3(0, 1, 0))).y, -40.0f, 1e-3f);
  EXPECT_NEAR(eulerXyzDegrees(glm::angleAxis(glm::radians(120.0f), glm::vec3(0, 0, 1))).z, 120.0f, 1e-3f);
  // X turns first: (90, 0, 90) takes +y to +z by x, then +z stays put under z.
  const glm::quat q = quatFromEulerXyzDegrees({90, 0, 90});
  const glm::vec3 y = q * glm::vec3(0, 1, 0);
  EXPECT_NEAR(y.z, 1.0f, 1e-5f);
  const glm::vec3 x = q * glm::vec3(1, 0, 0);
  EXPECT_NEAR(x.y, 1.0f, 1e-5f);
}

TEST(Euler, RoundTripsOverAGrid) {
  for (float a = -170; a <= 170; a += 37)
    for (float b = -85; b <= 85; b += 23)
      for (float c = -170; c <= 170; c += 41) {
        const glm::quat q = quatFromEulerXyzDegrees({a, b, c});
        const glm::vec3 e = eulerXyzDegrees(q);
        EXPECT_NEAR(e.x, a, 1e-2f);
        EXPECT_NEAR(e.y, b, 1e-2f);
        EXPECT_NEAR(e.z, c, 1e-2f);
        EXPECT_LT(angleBetween(quatFromEulerXyzDegrees(e), q), 1e-2f);
      }
}

TEST(Euler, GimbalLockStillGivesTheSameRotation) {
  for (float y : {90.0f, -90.0f}) {
    const glm::quat q = quatFromEulerXyzDegrees({25, y, 40});
    const glm::vec3 e = eulerXyzDegrees(q);
    EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.y) && std::isfinite(e.z));
    EXPECT_LT(angleBetween(quatFromEulerXyzDegrees(e), q), 0.05f);
  }
}

}  // namespace
}  // namespace skin
