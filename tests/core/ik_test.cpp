// Dragging a joint as an end effector: CCD over a chain of ancestors.
#include <gtest/gtest.h>

#include <random>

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


// The eight-joint tube with limits on the joints CCD turns for effector 7 (chain of 4: joints 6,
// 5, 4 and 3): hinges about z, x and z (the tube runs along +y), a cone on joint 3.
const glm::vec3 kHingeAxis[8] = {{}, {}, {}, {}, {0, 0, 1}, {1, 0, 0}, {0, 0, 1}, {}};
JointLimits tubeLimits() {
  JointLimits l;
  for (int j : {4, 5, 6}) l.set(j, JointLimit::hinge(kHingeAxis[j], -0.3f, 1.2f));
  l.set(3, JointLimit::cone({0, 1, 0}, 0.7f, -0.4f, 0.4f));
  return l;
}

bool chainWithin(const Model& m, const Pose& pose, const JointLimits& limits) {
  for (const auto& [node, limit] : limits.entries())
    if (!withinLimit(limit, m.nodes[node].rest.rotation, pose.local[node].rotation, 1e-4f)) return false;
  return true;
}

TEST(Ik, WithLimitsNeverLeavesThem) {
  Model m = makeEightInfluenceRig();
  const JointLimits limits = tubeLimits();
  std::mt19937 rng(21);
  std::uniform_real_distribution<float> coord(-2.5f, 2.5f), height(0.5f, 4.0f);
  Pose pose = restPose(m);
  for (int i = 0; i < 60; ++i) {
    const glm::vec3 target(coord(rng), height(rng), coord(rng));  // many out of reach or of the limits' reach
    IkOptions opt{4, 16, 1e-4f};
    opt.limits = &limits;
    if (i % 4 == 0) pose = restPose(m);
    solveCcd(m, pose, 7, target, opt);
    ASSERT_TRUE(chainWithin(m, pose, limits)) << i;
    for (int j = 0; j < 3; ++j) ASSERT_EQ(pose.local[j].rotation, m.nodes[j].rest.rotation) << "above the chain, " << i;
  }
}

TEST(Ik, WithLimitsReachesWhatTheLimitsAllow) {
  // A target some pose within the limits reaches: CCD, turning each hinge about its axis only,
  // gets there too (most of the time: CCD has local minima; it never leaves the limits).
  Model m = makeEightInfluenceRig();
  const JointLimits limits = tubeLimits();
  std::mt19937 rng(23);
  std::uniform_real_distribution<float> bend(-0.3f, 1.2f), swing(-0.5f, 0.5f);
  int reached = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    Pose somewhere = restPose(m);
    for (int j : {4, 5, 6}) setRotation(somewhere, j, glm::angleAxis(bend(rng), kHingeAxis[j]));
    setRotation(somewhere, 3, glm::angleAxis(swing(rng), glm::vec3(1, 0, 0)) * glm::angleAxis(swing(rng), glm::vec3(0, 0, 1)));
    ASSERT_TRUE(chainWithin(m, somewhere, limits));
    const glm::vec3 target(worldTransforms(m, somewhere)[7][3]);
    Pose pose = restPose(m);
    IkOptions opt{4, 64, 1e-4f};
    opt.limits = &limits;
    const IkResult r = solveCcd(m, pose, 7, target, opt);
    EXPECT_TRUE(chainWithin(m, pose, limits)) << i;
    reached += r.distance < 1e-2f;
  }
  EXPECT_GE(reached, n * 3 / 4);
}

TEST(Ik, AChainOutsideItsLimitsIsBroughtInside) {
  Model m = makeEightInfluenceRig();
  const JointLimits limits = tubeLimits();
  Pose pose = restPose(m);
  setRotation(pose, 5, glm::angleAxis(2.5f, glm::vec3(0, 0, 1)));  // past the hinge's 1.2
  setRotation(pose, 3, glm::angleAxis(1.5f, glm::vec3(1, 0, 0)));  // outside the cone
  const glm::vec3 here(worldTransforms(m, pose)[7][3]);
  IkOptions opt{4, 8, 1e-4f};
  opt.limits = &limits;
  solveCcd(m, pose, 7, here, opt);  // already at the target: no iteration would have touched it
  EXPECT_TRUE(chainWithin(m, pose, limits));
  // Without limits, a solve at the target changes nothing.
  Pose free = restPose(m);
  setRotation(free, 5, glm::angleAxis(2.5f, glm::vec3(0, 0, 1)));
  const Pose before = free;
  solveCcd(m, free, 7, glm::vec3(worldTransforms(m, free)[7][3]), {4, 8, 1e-4f});
  for (size_t j = 0; j < free.local.size(); ++j) EXPECT_EQ(free.local[j], before.local[j]) << j;
}

}  // namespace
}  // namespace skin
