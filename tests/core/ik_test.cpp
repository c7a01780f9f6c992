// Dragging a joint as an end effector: CCD over a chain of ancestors.
#include <gtest/gtest.h>

#include "core/gltf/import.h"
#include "core/rig/generate.h"
#include "core/rig/ik.h"
#include "test_paths.h"

namespace skin {
namespace {

TEST(Ik, ReachesAReachableTargetWithTheChain) {
  Model m = makeEightInfluenceRig();  // 8 joints in a line along +y, 0.5 apart
  Pose pose = restPose(m);
  const int effector = 7;
  const glm::vec3 target(1.2f, 2.6f, 0.3f);  // within reach of the last four bones
  IkResult r = solveCcd(m, pose, effector, target, {4, 64, 1e-4f});
  EXPECT_EQ(r.chainUsed, 4);
  EXPECT_LT(r.distance, 1e-3f);
  auto world = worldTransforms(m, pose);
  EXPECT_LT(glm::length(glm::vec3(world[effector][3]) - target), 1e-3f);
  // Joints above the chain did not move.
  Pose rest = restPose(m);
  for (int j = 0; j < 3; ++j) EXPECT_EQ(pose.local[j].rotation, rest.local[j].rotation) << j;
  // Bone lengths are kept: IK only rotates.
  for (int j = 1; j < 8; ++j)
    EXPECT_NEAR(glm::length(glm::vec3(world[j][3]) - glm::vec3(world[j - 1][3])), 0.5f, 1e-4f);
}

TEST(Ik, StretchesTowardAnUnreachableTarget) {
  Model m = makeEightInfluenceRig();
  Pose pose = restPose(m);
  const glm::vec3 target(10, 3, 0);
  IkResult r = solveCcd(m, pose, 7, target, {2, 64, 1e-4f});
  auto world = worldTransforms(m, pose);
  // With two bones of 0.5 from joint 5, the best is the chain pointing at the target.
  glm::vec3 base(world[5][3]);
  EXPECT_NEAR(r.distance, glm::length(target - base) - 1.0f, 1e-2f);
}

TEST(Ik, WorksUnderAScaledArmature) {
  // RobotExpressive's armature carries scale 100: the rotation must come out right anyway.
  Warnings w;
  auto m = importGltf(test::assetsDir() + "/RobotExpressive/RobotExpressive.glb", w);
  ASSERT_TRUE(m.ok());
  // The wrist: the joint below LowerArm.L ("Hand.L" is the name of a mesh node in this file).
  int lowerArm = -1;
  for (size_t n = 0; n < m->nodes.size(); ++n)
    if (m->nodes[n].name == "LowerArm.L") lowerArm = static_cast<int>(n);
  ASSERT_GE(lowerArm, 0);
  ASSERT_FALSE(m->nodes[lowerArm].children.empty());
  const int hand = m->nodes[lowerArm].children[0];
  Pose pose = restPose(*m);
  auto world = worldTransforms(*m, pose);
  const glm::vec3 start(world[hand][3]);
  const glm::vec3 target = start + glm::vec3(0.0f, 0.3f, 0.2f);
  IkResult r = solveCcd(*m, pose, hand, target, {3, 64, 1e-4f});
  EXPECT_LT(r.distance, 0.02f) << "from " << glm::length(target - start);
}

}  // namespace
}  // namespace skin
