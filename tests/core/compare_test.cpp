// LBS against DQS: distances, the largest one, and volumes only where they mean something.
#include <gtest/gtest.h>

#include "core/anim/sample.h"
#include "core/gltf/import.h"
#include "core/rig/generate.h"
#include "core/skinning/compare.h"
#include "test_paths.h"

namespace skin {
namespace {

TEST(Compare, CandyWrapperAtRestAndTwisted) {
  Model m = makeCandyWrapperRig();
  auto draws = skinnedDraws(m);
  MethodComparison rest = compareMethods(m, draws, restPose(m));
  EXPECT_LT(rest.largest, 1e-5f);
  EXPECT_TRUE(rest.closed);
  EXPECT_NEAR(rest.volumeOf(Method::Lbs) / rest.restVolume, 1.0, 1e-6);
  Pose twisted = restPose(m);
  applyAnimation(m, m.animations[0], 2.0f, twisted);
  MethodComparison c = compareMethods(m, draws, twisted);
  // At the joint LBS collapses to the axis while DQS keeps the radius: they differ by ~r.
  EXPECT_NEAR(c.largest, CandyWrapperShape::kRadius, 0.02f);
  EXPECT_LT(c.volumeOf(Method::Lbs), 0.9 * c.restVolume);
  EXPECT_NEAR(c.volumeOf(Method::Dqs) / c.restVolume, 1.0, 0.01);
  std::printf("[ compare ] candy wrapper twist 180: largest LBS-DQS distance %.4f (%.1f%% of size), volume LBS %.1f%%, DQS %.1f%%\n",
              c.largest, 100 * c.largest / c.modelSize, 100 * c.volumeOf(Method::Lbs) / c.restVolume, 100 * c.volumeOf(Method::Dqs) / c.restVolume);
}

TEST(Compare, OpenMeshesSaySo) {
  Warnings w;
  auto m = importGltf(test::assetsDir() + "/SimpleSkin/SimpleSkin.gltf", w);  // a flat strip
  ASSERT_TRUE(m.ok());
  MethodComparison c = compareMethods(*m, skinnedDraws(*m), restPose(*m));
  EXPECT_FALSE(c.closed);
}

}  // namespace
}  // namespace skin
