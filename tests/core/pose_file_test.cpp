// Saving and loading poses as JSON by joint name.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/rig/generate.h"
#include "core/rig/pose_file.h"

namespace skin {
namespace {

TEST(PoseFile, RoundTripsEveryJoint) {
  Model m = makeEightInfluenceRig();
  Pose pose = restPose(m);
  setRotation(pose, 3, glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 2, 3))));
  pose.local[5].translation = glm::vec3(0.1f, 0.6f, -0.2f);
  pose.local[6].scale = glm::vec3(1.5f);
  const auto path = std::filesystem::temp_directory_path() / ("skinlab-pose-" + std::to_string(::getpid()) + ".json");
  ASSERT_TRUE(savePose(m, pose, path.string()).ok());
  Pose back = restPose(m);
  Warnings w;
  ASSERT_TRUE(loadPose(m, path.string(), back, w).ok());
  EXPECT_TRUE(w.empty());
  for (int j = 0; j < 8; ++j) {
    EXPECT_LT(glm::length(back.local[j].translation - pose.local[j].translation), 1e-6f) << j;
    EXPECT_GT(std::abs(glm::dot(back.local[j].rotation, pose.local[j].rotation)), 1 - 1e-6f) << j;
    EXPECT_LT(glm::length(back.local[j].scale - pose.local[j].scale), 1e-6f) << j;
  }
  std::filesystem::remove(path);
}

TEST(PoseFile, UnknownJointsWarnAndBadValuesFailWholly) {
  Model m = makeCandyWrapperRig();
  Pose pose = restPose(m);
  Warnings w;
  ASSERT_TRUE(poseFromJson(m, R"({"joints":{"Nobody":{"rotation":[0,0,0,1]},"Tip":{"translation":[2,0,0]}}})",
                           "p.json", pose, w)
                  .ok());
  ASSERT_EQ(w.items.size(), 1u);
  EXPECT_NE(w.items[0].find("joints.Nobody"), std::string::npos);
  EXPECT_EQ(pose.local[1].translation, glm::vec3(2, 0, 0));
  Pose before = pose;
  Status bad = poseFromJson(m, R"({"joints":{"Base":{"rotation":[0,0,1]},"Tip":{"translation":[9,9,9]}}})", "p.json",
                            pose, w);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("p.json: joints.Base.rotation"), std::string::npos) << bad.error().message;
  EXPECT_EQ(pose.local[1].translation, before.local[1].translation);  // nothing applied
  EXPECT_FALSE(poseFromJson(m, "[1,2]", "p.json", pose, w).ok());
}

}  // namespace
}  // namespace skin
