// Sampling of glTF animation curves: STEP, LINEAR (slerp), CUBICSPLINE and clamping.
#include <gtest/gtest.h>

#include <cmath>

#include "core/anim/sample.h"

namespace skin {
namespace {

AnimSampler scalarSampler(Interpolation in, std::vector<float> times, std::vector<float> values) {
  AnimSampler s;
  s.interpolation = in;
  s.times = std::move(times);
  s.values = std::move(values);
  s.width = 1;
  return s;
}

TEST(Sample, StepHoldsTheEarlierKey) {
  AnimSampler s = scalarSampler(Interpolation::Step, {0, 1, 2}, {10, 20, 30});
  float v;
  sampleValues(s, 0.99f, &v, false);
  EXPECT_EQ(v, 10);
  sampleValues(s, 1.0f, &v, false);
  EXPECT_EQ(v, 20);
  sampleValues(s, 1.5f, &v, false);
  EXPECT_EQ(v, 20);
}

TEST(Sample, LinearInterpolatesAndClamps) {
  AnimSampler s = scalarSampler(Interpolation::Linear, {1, 3}, {10, 30});
  float v;
  sampleValues(s, 2.0f, &v, false);
  EXPECT_FLOAT_EQ(v, 20);
  sampleValues(s, -5.0f, &v, false);
  EXPECT_FLOAT_EQ(v, 10);
  sampleValues(s, 99.0f, &v, false);
  EXPECT_FLOAT_EQ(v, 30);
}

TEST(Sample, RotationSlerpKeepsConstantAngularSpeed) {
  AnimSampler s;
  s.width = 4;
  s.times = {0, 1};
  glm::quat a = glm::angleAxis(0.0f, glm::vec3(0, 0, 1));
  glm::quat b = glm::angleAxis(glm::radians(120.0f), glm::vec3(0, 0, 1));
  s.values = {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w};
  float q[4];
  sampleValues(s, 0.25f, q, true);
  glm::quat got = glm::normalize(glm::quat(q[3], q[0], q[1], q[2]));
  EXPECT_NEAR(glm::degrees(glm::angle(got)), 30.0f, 1e-3f);  // nlerp would give about 26.3
}

TEST(Sample, RotationTakesTheShortArc) {
  AnimSampler s;
  s.width = 4;
  s.times = {0, 1};
  glm::quat a = glm::angleAxis(glm::radians(10.0f), glm::vec3(1, 0, 0));
  glm::quat b = -glm::angleAxis(glm::radians(50.0f), glm::vec3(1, 0, 0));  // same rotation, other hemisphere
  s.values = {a.x, a.y, a.z, a.w, b.x, b.y, b.z, b.w};
  float q[4];
  sampleValues(s, 0.5f, q, true);
  glm::quat got = glm::normalize(glm::quat(q[3], q[0], q[1], q[2]));
  EXPECT_NEAR(glm::degrees(glm::angle(got)), 30.0f, 1e-3f);
}

TEST(Sample, CubicSplineFollowsHermite) {
  // keys: (in, value, out) per key. p0 = 1, m0 = 2 (out), p1 = 3, m1 = -1 (in), dt = 2.
  AnimSampler s = scalarSampler(Interpolation::CubicSpline, {0, 2}, {0, 1, 2, -1, 3, 0});
  for (float t : {0.0f, 0.5f, 1.0f, 1.7f, 2.0f}) {
    float u = t / 2, dt = 2;
    float want = (2 * u * u * u - 3 * u * u + 1) * 1 + (u * u * u - 2 * u * u + u) * dt * 2 +
                 (-2 * u * u * u + 3 * u * u) * 3 + (u * u * u - u * u) * dt * -1;
    float v;
    sampleValues(s, t, &v, false);
    EXPECT_NEAR(v, want, 1e-5f) << t;
  }
  float v;
  sampleValues(s, 5.0f, &v, false);
  EXPECT_FLOAT_EQ(v, 3);  // clamps to the last value, not its tangent
}

TEST(Sample, ApplyAnimationWritesPoseAndWeights) {
  Model m;
  m.nodes.resize(1);
  m.nodes[0].morphWeights = {0, 0};
  m.nodeOrder = {0};
  Animation a;
  AnimSampler tr;
  tr.width = 3;
  tr.times = {0, 1};
  tr.values = {0, 0, 0, 2, 4, 6};
  AnimSampler w;
  w.width = 2;
  w.times = {0, 1};
  w.values = {0, 1, 1, 0};
  a.samplers = {tr, w};
  a.channels = {{0, AnimPath::Translation, 0}, {0, AnimPath::Weights, 1}};
  Pose pose = restPose(m);
  applyAnimation(m, a, 0.5f, pose);
  EXPECT_EQ(pose.local[0].translation, glm::vec3(1, 2, 3));
  EXPECT_FLOAT_EQ(pose.morphWeights[0][0], 0.5f);
  EXPECT_FLOAT_EQ(pose.morphWeights[0][1], 0.5f);
}

}  // namespace
}  // namespace skin
