// Dual quaternion and polar decomposition math that DQS stands on.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "core/math/dual_quat.h"
#include "test_math.h"
#include "core/math/polar.h"
#include "core/math/transform.h"

namespace skin {
namespace {

using test::maxDiff;

glm::mat4 rigid(float angleDeg, glm::vec3 axis, glm::vec3 t) {
  return glm::translate(glm::mat4(1), t) * glm::rotate(glm::mat4(1), glm::radians(angleDeg), glm::normalize(axis));
}

TEST(DualQuat, RigidMatrixRoundTrip) {
  for (float angle : {0.0f, 1.0f, 45.0f, 90.0f, 179.0f, 180.0f, 270.0f}) {
    glm::mat4 m = rigid(angle, {0.3f, -1, 0.5f}, {1.5f, -2, 0.25f});
    DualQuat dq = dualQuatFromMatrix(m);
    EXPECT_LT(maxDiff(toMatrix(dq), m), 1e-5f) << angle;
    glm::vec3 p(0.7f, -0.2f, 3);
    glm::vec3 want = glm::vec3(m * glm::vec4(p, 1));
    EXPECT_LT(glm::length(transformPoint(normalize(dq), p) - want), 1e-5f) << angle;
  }
}

TEST(DualQuat, UnitAfterNormalize) {
  DualQuat dq = dualQuatFromMatrix(rigid(60, {1, 1, 0}, {3, 0, -1}));
  DualQuat scaled{dq.real * 2.5f, dq.dual * 2.5f};
  DualQuat u = normalize(scaled);
  EXPECT_NEAR(glm::length(u.real), 1.0f, 1e-6f);
  EXPECT_NEAR(glm::dot(u.real, u.dual), 0.0f, 1e-6f);
  EXPECT_LT(glm::length(translationOf(u) - glm::vec3(3, 0, -1)), 1e-5f);
}

// q and -q are the same rotation; blending them without the hemisphere flip cancels to zero,
// with the flip (what DQS does against the pivot) it gives back the rotation.
TEST(DualQuat, AntipodalBlendNeedsHemisphereFlip) {
  DualQuat a = dualQuatFromMatrix(rigid(30, {0, 0, 1}, {1, 0, 0}));
  DualQuat b{-a.real, -a.dual};
  glm::quat naive = a.real * 0.5f + b.real * 0.5f;
  EXPECT_LT(glm::length(naive), 1e-6f);
  float sign = glm::dot(a.real, b.real) < 0 ? -1.0f : 1.0f;
  DualQuat blended{a.real * 0.5f + b.real * (0.5f * sign), a.dual * 0.5f + b.dual * (0.5f * sign)};
  EXPECT_LT(maxDiff(toMatrix(blended), toMatrix(a)), 1e-5f);
}

TEST(Polar, SeparatesScaleFromRotation) {
  glm::mat4 r = rigid(70, {1, 2, 3}, {0, 0, 0});
  glm::mat3 s = glm::mat3(glm::scale(glm::mat4(1), glm::vec3(2, 0.5f, 3)));
  s[1][0] = s[0][1] = 0.2f;  // symmetric shear
  glm::mat3 a = glm::mat3(r) * s;
  PolarParts p = polarDecompose(glm::dmat3(a));
  EXPECT_FALSE(p.reflected);
  EXPECT_NEAR(glm::determinant(p.rotation), 1.0, 1e-9);
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(p.rotation[c][k], glm::mat3(r)[c][k], 1e-5);
      EXPECT_NEAR(p.stretch[c][k], s[c][k], 1e-5);
    }
}

TEST(Polar, ReportsReflection) {
  glm::mat3 a = glm::mat3(glm::scale(glm::mat4(1), glm::vec3(-1, 1, 1)));
  PolarParts p = polarDecompose(glm::dmat3(a));
  EXPECT_TRUE(p.reflected);
  EXPECT_NEAR(glm::determinant(p.rotation), 1.0, 1e-9);
}

TEST(SplitJoint, TwoPhaseReproducesScaledMatrix) {
  glm::mat4 m = rigid(40, {0, 1, 0}, {1, 2, 3}) * glm::scale(glm::mat4(1), glm::vec3(100.0f));
  SplitJoint s = splitJointMatrix(m);
  EXPECT_FALSE(s.reflected);
  glm::vec3 p(0.01f, 0.02f, -0.03f);
  glm::vec3 want = glm::vec3(m * glm::vec4(p, 1));
  glm::vec3 got = transformPoint(normalize(s.rigid), s.stretch * p);
  EXPECT_LT(glm::length(got - want), 1e-4f);
}

TEST(Transform, DecomposeInvertsToMatrix) {
  Trs t;
  t.translation = {1, -2, 3};
  t.rotation = glm::normalize(glm::quat(0.9f, 0.1f, -0.3f, 0.2f));
  t.scale = {2, 0.5f, 1.5f};
  Trs back = decompose(toMatrix(t));
  EXPECT_LT(glm::length(back.translation - t.translation), 1e-5f);
  EXPECT_GT(std::abs(glm::dot(back.rotation, t.rotation)), 1 - 1e-5f);
  EXPECT_LT(glm::length(back.scale - t.scale), 1e-5f);
  Trs mirrored = decompose(glm::scale(glm::mat4(1), glm::vec3(-2, 1, 1)));
  EXPECT_LT(maxDiff(toMatrix(mirrored), glm::scale(glm::mat4(1), glm::vec3(-2, 1, 1))), 1e-5f);
}

}  // namespace
}  // namespace skin
