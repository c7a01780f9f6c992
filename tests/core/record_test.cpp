// Setting keys from the current pose and playing them back.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/anim/record.h"
#include "core/anim/sample.h"
#include "core/rig/generate.h"

namespace skin {
namespace {

TEST(Record, KeysPlayBackAndInterpolate) {
  Model m = makeCandyWrapperRig();
  Animation a;
  a.name = "mine";
  Pose p = restPose(m);
  setKey(m, p, 0.0f, a);
  setRotation(p, 1, glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1)));
  setKey(m, p, 1.0f, a);
  EXPECT_FLOAT_EQ(a.start, 0.0f);
  EXPECT_FLOAT_EQ(a.end, 1.0f);
  Pose mid = restPose(m);
  applyAnimation(m, a, 0.5f, mid);
  EXPECT_NEAR(glm::degrees(glm::angle(mid.local[1].rotation)), 45.0f, 1e-3f);
  // A key at an existing time replaces it rather than adding one.
  setRotation(p, 1, glm::angleAxis(glm::radians(30.0f), glm::vec3(0, 0, 1)));
  setKey(m, p, 1.0f, a);
  EXPECT_EQ(a.samplers[0].times.size(), 2u);
  Pose end = restPose(m);
  applyAnimation(m, a, 1.0f, end);
  EXPECT_NEAR(glm::degrees(glm::angle(end.local[1].rotation)), 30.0f, 1e-3f);
  // Keys set out of order land in order.
  setKey(m, restPose(m), 0.5f, a);
  EXPECT_EQ(a.samplers[0].times, (std::vector<float>{0.0f, 0.5f, 1.0f}));
}

TEST(Record, ExportsAPoseSequence) {
  Model m = makeCandyWrapperRig();
  Animation a;
  a.name = "mine";
  setKey(m, restPose(m), 0.0f, a);
  setKey(m, restPose(m), 2.0f, a);
  auto doc = nlohmann::json::parse(keysToJson(m, a));
  ASSERT_EQ(doc["keys"].size(), 2u);
  EXPECT_EQ(doc["keys"][1]["time"], 2.0);
  EXPECT_TRUE(doc["keys"][0]["joints"].contains("Tip"));
}

}  // namespace
}  // namespace skin
