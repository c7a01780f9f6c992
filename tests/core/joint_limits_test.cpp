// Joint limits: hinge projection and range, swing-twist cones, relative to the rest rotation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/rig/generate.h"
#include "core/rig/joint_limits.h"

namespace skin {
namespace {

const glm::vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);

// The angle between two rotations (sign of the quaternion ignored).
float angleBetween(const glm::quat& a, const glm::quat& b) {
  glm::quat d = glm::inverse(a) * b;
  if (d.w < 0) d = -d;
  return 2 * std::atan2(glm::length(glm::vec3(d.x, d.y, d.z)), d.w);
}

glm::quat randomRotation(std::mt19937& rng) {
  std::normal_distribution<float> n;
  return glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
}

TEST(HingeLimit, InsideTheRangeIsUnchanged) {
  const JointLimit elbow = JointLimit::hinge(Z, glm::radians(-5.0f), glm::radians(150.0f));
  const glm::quat rest = glm::angleAxis(0.8f, glm::normalize(glm::vec3(1, 2, -1)));
  for (float deg : {-5.0f, -2.0f, 0.0f, 30.0f, 90.0f, 149.0f, 150.0f}) {
    const glm::quat local = rest * glm::angleAxis(glm::radians(deg), Z);
    EXPECT_LT(angleBetween(clampToLimit(elbow, rest, local), local), 1e-5f) << deg;
    EXPECT_TRUE(withinLimit(elbow, rest, local)) << deg;
  }
  // Exactly inside: the same quaternion back, bit for bit.
  const glm::quat local = rest * glm::angleAxis(0.5f, Z);
  EXPECT_EQ(clampToLimit(elbow, rest, local), local);
}

TEST(HingeLimit, OutsideTheRangeGoesToTheNearerEnd) {
  const float lo = glm::radians(-5.0f), hi = glm::radians(150.0f);
  const JointLimit elbow = JointLimit::hinge(Z, lo, hi);
  const glm::quat rest = glm::angleAxis(-0.4f, X);
  auto clampedAngle = [&](float deg) {
    const glm::quat out = clampToLimit(elbow, rest, rest * glm::angleAxis(glm::radians(deg), Z));
    return glm::degrees(twistAngle(glm::inverse(rest) * out, Z));
  };
  EXPECT_NEAR(clampedAngle(-30), -5, 1e-3f);
  EXPECT_NEAR(clampedAngle(160), 150, 1e-3f);
  EXPECT_NEAR(clampedAngle(179), 150, 1e-3f);
  // -170 degrees is 40 past 150 around the circle and 165 short of -5: the nearer end is 150.
  EXPECT_NEAR(clampedAngle(-170), 150, 1e-3f);
  EXPECT_NEAR(clampedAngle(-100), -5, 1e-3f);
  EXPECT_FALSE(withinLimit(elbow, rest, rest * glm::angleAxis(glm::radians(-30.0f), Z)));
}

TEST(HingeLimit, ProjectsAnyRotationOntoTheAxis) {
  const JointLimit knee = JointLimit::hinge(X, glm::radians(-5.0f), glm::radians(150.0f));
  const glm::quat rest = glm::angleAxis(1.1f, glm::normalize(glm::vec3(0.3f, -1, 0.2f)));
  // A swing about an axis perpendicular to the hinge, after a hinge turn of 0.7: the swing goes.
  for (const glm::vec3& swingAxis : {Y, Z, glm::normalize(glm::vec3(0, 1, 1))}) {
    const glm::quat local = rest * glm::angleAxis(0.4f, swingAxis) * glm::angleAxis(0.7f, X);
    const glm::quat out = clampToLimit(knee, rest, local);
    EXPECT_LT(angleBetween(out, rest * glm::angleAxis(0.7f, X)), 1e-5f);
  }
  // A pure swing has no hinge part: back to the rest.
  EXPECT_LT(angleBetween(clampToLimit(knee, rest, rest * glm::angleAxis(0.9f, Y)), rest), 1e-5f);
  // Projection and clamp together: a hinge turn past the range with a sideways part.
  const glm::quat out = clampToLimit(knee, rest, rest * glm::angleAxis(0.3f, Z) * glm::angleAxis(glm::radians(170.0f), X));
  EXPECT_LT(angleBetween(out, rest * glm::angleAxis(glm::radians(150.0f), X)), 1e-5f);
  // Whatever goes in, what comes out is a hinge turn within the range, and clamping it again keeps it.
  std::mt19937 rng(7);
  for (int i = 0; i < 500; ++i) {
    const glm::quat q = clampToLimit(knee, rest, randomRotation(rng));
    ASSERT_TRUE(withinLimit(knee, rest, q, 1e-4f)) << i;
    const glm::quat offset = glm::inverse(rest) * q;
    ASSERT_LT(glm::length(offset * X - X), 1e-4f) << "the hinge axis moved, " << i;
    ASSERT_LT(angleBetween(clampToLimit(knee, rest, q), q), 1e-4f) << i;
  }
}

TEST(ConeLimit, SwingWithinTheConeAndTwistWithinItsRangeAreUnchanged) {
  const JointLimit shoulder = JointLimit::cone(Y, glm::radians(60.0f), glm::radians(-45.0f), glm::radians(30.0f));
  const glm::quat rest = glm::angleAxis(0.5f, Z);
  const glm::quat local = rest * glm::angleAxis(glm::radians(50.0f), glm::normalize(glm::vec3(1, 0, 1))) *
                          glm::angleAxis(glm::radians(-40.0f), Y);
  EXPECT_LT(angleBetween(clampToLimit(shoulder, rest, local), local), 1e-5f);
  EXPECT_TRUE(withinLimit(shoulder, rest, local));
}

TEST(ConeLimit, SwingOutsideTheConeStopsAtItsEdgeInTheSameDirection) {
  const float cone = glm::radians(60.0f);
  const JointLimit hip = JointLimit::cone(Y, cone, glm::radians(-45.0f), glm::radians(45.0f));
  const glm::quat rest = glm::angleAxis(-0.3f, X);
  const glm::vec3 swingAxis = glm::normalize(glm::vec3(1, 0, 2));
  const glm::quat local = rest * glm::angleAxis(glm::radians(100.0f), swingAxis) * glm::angleAxis(glm::radians(20.0f), Y);
  const glm::quat out = clampToLimit(hip, rest, local);
  const glm::quat offset = glm::inverse(rest) * out;
  // The bone (Y in the rest frame) stands at the cone's edge, in the plane it was swung in.
  const glm::vec3 bone = offset * Y;
  EXPECT_NEAR(std::acos(glm::clamp(glm::dot(bone, Y), -1.0f, 1.0f)), cone, 1e-4f);
  EXPECT_NEAR(glm::dot(bone, swingAxis), 0, 1e-5f);
  EXPECT_GT(glm::dot(bone, glm::cross(swingAxis, Y)), 0);  // the same side, not mirrored
  // The twist is kept.
  EXPECT_NEAR(glm::degrees(twistAngle(offset, Y)), 20, 1e-2f);
  EXPECT_LT(angleBetween(out, rest * glm::angleAxis(cone, swingAxis) * glm::angleAxis(glm::radians(20.0f), Y)), 1e-5f);
}

TEST(ConeLimit, TwistOutsideItsRangeIsClampedAndTheSwingKept) {
  const JointLimit wrist = JointLimit::cone(X, glm::radians(80.0f), glm::radians(-30.0f), glm::radians(10.0f));
  const glm::quat rest(1, 0, 0, 0);
  const glm::quat swing = glm::angleAxis(glm::radians(40.0f), Z);
  for (auto [twistIn, twistOut] : {std::pair{50.0f, 10.0f}, std::pair{-60.0f, -30.0f}, std::pair{5.0f, 5.0f}}) {
    const glm::quat out = clampToLimit(wrist, rest, swing * glm::angleAxis(glm::radians(twistIn), X));
    EXPECT_LT(angleBetween(out, swing * glm::angleAxis(glm::radians(twistOut), X)), 1e-5f) << twistIn;
    EXPECT_LT(glm::length(out * X - swing * X), 1e-5f) << "the bone's direction is the swing's";
  }
}

TEST(ConeLimit, EveryRotationComesOutInsideAndStaysPut) {
  const JointLimit cone = JointLimit::cone(glm::normalize(glm::vec3(0.2f, 1, -0.1f)), glm::radians(70.0f),
                                           glm::radians(-50.0f), glm::radians(20.0f));
  const glm::quat rest = glm::angleAxis(2.0f, glm::normalize(glm::vec3(1, 1, 0)));
  std::mt19937 rng(11);
  for (int i = 0; i < 500; ++i) {
    const glm::quat q = clampToLimit(cone, rest, randomRotation(rng));
    const glm::quat offset = glm::inverse(rest) * q;
    const float swung = std::acos(glm::clamp(glm::dot(offset * cone.axis, cone.axis), -1.0f, 1.0f));
    ASSERT_LE(swung, cone.swing + 1e-3f) << i;
    const float twist = twistAngle(offset, cone.axis);
    ASSERT_GE(twist, cone.minTwist - 1e-4f) << i;
    ASSERT_LE(twist, cone.maxTwist + 1e-4f) << i;
    ASSERT_TRUE(withinLimit(cone, rest, q, 1e-3f)) << i;
  }
}

TEST(JointLimit, InvalidLimitsSayWhy) {
  EXPECT_FALSE(invalidLimit(JointLimit{}));
  EXPECT_FALSE(invalidLimit(JointLimit::hinge(Z, -0.1f, 2.6f)));
  JointLimit zeroAxis = JointLimit::hinge(Z, 0, 1);
  zeroAxis.axis = glm::vec3(0);
  EXPECT_TRUE(invalidLimit(zeroAxis));
  EXPECT_NE(invalidLimit(JointLimit::hinge(Z, 1, 0))->find("min > max"), std::string::npos);
  EXPECT_TRUE(invalidLimit(JointLimit::hinge(Z, -4, 0)));
  EXPECT_TRUE(invalidLimit(JointLimit::hinge(Z, 0, NAN)));
  EXPECT_TRUE(invalidLimit(JointLimit::cone(Y, -0.1f, 0, 0)));
  EXPECT_TRUE(invalidLimit(JointLimit::cone(Y, 1, 0.5f, -0.5f)));
  EXPECT_FALSE(invalidLimit(JointLimit::cone(Y, 3.14159f, -3.14159f, 3.14159f)));
}

TEST(JointLimits, ByNodeAndAppliedToAPose) {
  Model m = makeCandyWrapperRig();  // Base (0) -> Tip (1)
  JointLimits limits;
  EXPECT_TRUE(limits.empty());
  limits.set(1, JointLimit::hinge(Z, 0, glm::radians(90.0f)));
  ASSERT_NE(limits.find(1), nullptr);
  EXPECT_EQ(limits.find(0), nullptr);
  Pose pose = restPose(m);
  setRotation(pose, 1, m.nodes[1].rest.rotation * glm::angleAxis(glm::radians(120.0f), Z));
  setRotation(pose, 0, glm::angleAxis(2.0f, X));  // free: left alone
  const glm::quat base = pose.local[0].rotation;
  limits.clampPose(m, pose);
  EXPECT_EQ(pose.local[0].rotation, base);
  EXPECT_LT(angleBetween(pose.local[1].rotation, m.nodes[1].rest.rotation * glm::angleAxis(glm::radians(90.0f), Z)), 1e-5f);
  limits.set(1, JointLimit{});  // None removes the entry
  EXPECT_TRUE(limits.empty());
}

}  // namespace
}  // namespace skin
