// The textbook artifacts, measured: candy wrapper under a 180-degree twist and joint collapse
// under a 150-degree bend, on the project's candy-wrapper rig.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/anim/sample.h"
#include "core/mesh/measure.h"
#include "core/rig/generate.h"
#include "core/skinning/skin_model.h"

namespace skin {
namespace {

struct Posed {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> triangles;
};

Posed pose(const Model& m, int animation, float t, Method method) {
  Pose p = restPose(m);
  if (animation >= 0) applyAnimation(m, m.animations[animation], t, p);
  auto draws = skinnedDraws(m);
  auto out = deformDraws(m, draws, p, {method, Kernel::Reference, 1});
  return {out[0].positions, m.meshes[0].primitives[0].triangles()};
}

TEST(Artifacts, CandyWrapperRigIsClosed) {
  Model m = makeCandyWrapperRig();
  const Primitive& prim = m.meshes[0].primitives[0];
  EXPECT_TRUE(isClosedManifold(prim.positions, prim.triangles()));
  double v = enclosedVolume(prim.positions, prim.triangles());
  const double r = CandyWrapperShape::kRadius, len = CandyWrapperShape::kLength;
  EXPECT_NEAR(v, M_PI * r * r * len, 0.01 * M_PI * r * r * len);  // a 48-gon is within 1% of the circle
}

TEST(Artifacts, TwistCollapsesLbsNotDqs) {
  using S = CandyWrapperShape;
  Model m = makeCandyWrapperRig();
  const glm::vec3 joint(S::kJointX, 0, 0), axis(1, 0, 0);
  Posed rest = pose(m, -1, 0, Method::Lbs);
  const double restArea = crossSectionArea(rest.positions, rest.triangles, joint, axis);
  ASSERT_GT(restArea, 0.9 * M_PI * S::kRadius * S::kRadius);
  Posed lbs = pose(m, 0, S::kDuration, Method::Lbs);
  Posed dqs = pose(m, 0, S::kDuration, Method::Dqs);
  const double lbsShare = crossSectionArea(lbs.positions, lbs.triangles, joint, axis) / restArea;
  const double dqsShare = crossSectionArea(dqs.positions, dqs.triangles, joint, axis) / restArea;
  std::printf("[ candy wrapper ] twist 180 deg, cross-section at the joint: LBS %.1f%%, DQS %.1f%% of rest (%.5f)\n",
              100 * lbsShare, 100 * dqsShare, restArea);
  EXPECT_LT(lbsShare, 0.10);
  EXPECT_GT(dqsShare, 0.90);
}

TEST(Artifacts, BendLosesMoreVolumeUnderLbs) {
  using S = CandyWrapperShape;
  Model m = makeCandyWrapperRig();
  Posed rest = pose(m, -1, 0, Method::Lbs);
  const double v0 = enclosedVolume(rest.positions, rest.triangles);
  Posed lbs = pose(m, 1, S::kDuration, Method::Lbs);
  Posed dqs = pose(m, 1, S::kDuration, Method::Dqs);
  const double lbsLoss = 1 - enclosedVolume(lbs.positions, lbs.triangles) / v0;
  const double dqsLoss = 1 - enclosedVolume(dqs.positions, dqs.triangles) / v0;
  std::printf("[ candy wrapper ] bend 150 deg, volume lost: LBS %.1f%%, DQS %.1f%%\n", 100 * lbsLoss, 100 * dqsLoss);
  EXPECT_GT(lbsLoss, dqsLoss);
  EXPECT_GT(lbsLoss, 0.05);  // the collapse is real, not float noise
}

TEST(Artifacts, TwistIsProgressiveUnderLbs) {
  // The collapse grows with the twist angle: the section shrinks monotonically to 180 degrees.
  using S = CandyWrapperShape;
  Model m = makeCandyWrapperRig();
  const glm::vec3 joint(S::kJointX, 0, 0), axis(1, 0, 0);
  double previous = 1e9;
  for (int step = 0; step <= 6; ++step) {
    Posed lbs = pose(m, 0, S::kDuration * step / 6, Method::Lbs);
    double area = crossSectionArea(lbs.positions, lbs.triangles, joint, axis);
    EXPECT_LT(area, previous + 1e-9) << step;
    previous = area;
  }
}

}  // namespace
}  // namespace skin
