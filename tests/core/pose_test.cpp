// Forward kinematics and the pose API the viewer's joint drag goes through.
#include <gtest/gtest.h>

#include "core/gltf/import.h"
#include "core/rig/generate.h"
#include "core/rig/pose.h"
#include "test_math.h"
#include "test_paths.h"

namespace skin {
namespace {

using test::maxDiff;

TEST(Pose, RestPoseWorldTransformsComposeParents) {
  Model m = makeCandyWrapperRig();
  Pose p = restPose(m);
  p.local[0].translation = glm::vec3(0, 2, 0);
  p.local[0].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  auto world = worldTransforms(m, p);
  // Tip sits 1 along the base's x, which the base turned onto +y.
  EXPECT_LT(glm::length(glm::vec3(world[1][3]) - glm::vec3(0, 3, 0)), 1e-6f);
}

TEST(Pose, SubtreeUpdateMatchesFullForwardKinematics) {
  Warnings w;
  auto m = importGltf(test::assetsDir() + "/RobotExpressive/RobotExpressive.glb", w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  Pose p = restPose(*m);
  auto world = worldTransforms(*m, p);
  const int joint = m->skins[0].joints[5];
  setRotation(p, joint, glm::quat(0.8f, 0.3f, -0.2f, 0.1f));  // not unit on purpose
  EXPECT_NEAR(glm::length(p.local[joint].rotation), 1.0f, 1e-6f);
  updateSubtree(*m, p, joint, world);
  auto full = worldTransforms(*m, p);
  for (size_t n = 0; n < full.size(); ++n) EXPECT_LT(maxDiff(world[n], full[n]), 1e-4f) << n;
}

TEST(Pose, BindPosePutsJointsAtTheirInverseBindMatrices) {
  Warnings w;
  auto m = importGltf(test::assetsDir() + "/RobotExpressive/RobotExpressive.glb", w);
  ASSERT_TRUE(m.ok());
  // RobotExpressive's rest pose differs from its bind pose on every joint (FBX2glTF).
  Pose rest = restPose(*m);
  Pose bind = bindPose(*m, 0);
  auto joints = jointMatrices(*m, 0, worldTransforms(*m, bind));
  for (size_t j = 0; j < m->skins[0].joints.size(); ++j)
    EXPECT_LT(maxDiff(joints[j], glm::mat4(1.0f)), 1e-3f) << j;
  auto restJoints = jointMatrices(*m, 0, worldTransforms(*m, rest));
  test::Worst moved;
  for (size_t j = 0; j < restJoints.size(); ++j) moved.add(maxDiff(restJoints[j], glm::mat4(1.0f)));
  EXPECT_GT(moved.value(), 0.01);
}

TEST(Pose, JointMatricesIgnoreTheMeshNode) {
  // The skinned mesh node of RiggedSimple sits under a transformed Armature; glTF says skinning
  // must not apply it, so the joint matrices depend on joints and inverse binds only.
  Warnings w;
  auto m = importGltf(test::assetsDir() + "/RiggedSimple/RiggedSimple.glb", w);
  ASSERT_TRUE(m.ok());
  int meshNode = -1;
  for (size_t n = 0; n < m->nodes.size(); ++n)
    if (m->nodes[n].skin >= 0) meshNode = static_cast<int>(n);
  ASSERT_GE(meshNode, 0);
  Pose p = restPose(*m);
  auto before = jointMatrices(*m, 0, worldTransforms(*m, p));
  p.local[meshNode].translation += glm::vec3(100, 0, 0);
  auto after = jointMatrices(*m, 0, worldTransforms(*m, p));
  for (size_t j = 0; j < before.size(); ++j) EXPECT_LT(maxDiff(before[j], after[j]), 1e-6f);
}

}  // namespace
}  // namespace skin
