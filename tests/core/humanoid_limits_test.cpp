// Joint limits inferred for humanoid bones: elbows and knees as hinges whose axes come from the
// rig's rest pose, generous cones for shoulders, hips and wrists; on the generated rigs and on the
// shared real ones.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "common/skeletons.h"
#include "core/gltf/import.h"
#include "core/motion/humanoid.h"
#include "core/motion/humanoid_limits.h"
#include "core/rig/generate.h"
#include "core/rig/large_rig.h"
#include "core/rig/two_bone_ik.h"
#include "test_paths.h"

namespace skin {
namespace {

using test::Convention;

// How the point `end` (world, at rest), carried by joint `middle`, moves between two hinge angles
// (degrees, from the rest).
glm::vec3 hingeMove(const Model& m, int middle, const glm::vec3& end, const JointLimit& hinge, float fromDegrees,
                    float toDegrees) {
  const auto rest = worldTransforms(m, restPose(m));
  auto endAt = [&](float degrees) {
    Pose pose = restPose(m);
    setRotation(pose, middle, m.nodes[middle].rest.rotation * glm::angleAxis(glm::radians(degrees), hinge.axis));
    return glm::vec3(worldTransforms(m, pose)[middle] * glm::inverse(rest[middle]) * glm::vec4(end, 1));
  };
  return endAt(toDegrees) - endAt(fromDegrees);
}

const InferredLimit* find(const HumanoidLimits& h, const std::string& bone) {
  for (const auto& j : h.joints)
    if (j.bone == bone) return &j;
  return nullptr;
}

// The checks every rig's hinges must pass: found, the rest allowed, and a bend of 60 degrees from
// the straight limb moving the hand toward the front and the foot toward the back.
void expectHinges(const Model& m, const HumanoidLimits& h, const std::string& what, float minToward = 0.5f) {
  for (const char* bone : {"leftLowerArm", "rightLowerArm", "leftLowerLeg", "rightLowerLeg"}) {
    const InferredLimit* j = find(h, bone);
    ASSERT_NE(j, nullptr) << what << " " << bone;
    ASSERT_TRUE(j->hinge) << what << " " << bone;
    EXPECT_FALSE(invalidLimit(j->limit)) << what << " " << bone;
    EXPECT_TRUE(withinLimit(j->limit, m.nodes[j->node].rest.rotation, m.nodes[j->node].rest.rotation));
    // The range is 150 degrees of flexion and 5 of hyper-extension from straight, seen from the
    // rest (and always holding the rest, within a half turn).
    const float rest = glm::degrees(j->restFlexion);
    EXPECT_NEAR(glm::degrees(j->limit.maxAngle), std::min(180.0f, std::max(0.0f, 150 - rest)), 1e-2f) << what << " " << bone;
    EXPECT_NEAR(glm::degrees(j->limit.minAngle), std::max(-180.0f, std::min(0.0f, -5 - rest)), 1e-2f) << what << " " << bone;
    const bool knee = std::string(bone).find("Leg") != std::string::npos;
    const glm::vec3 toward = knee ? -h.facing.front : h.facing.front;
    const float straight = glm::degrees(-j->restFlexion);
    const glm::vec3 move = hingeMove(m, j->node, j->limbEnd, j->limit, straight, straight + 60);
    EXPECT_GT(glm::dot(glm::normalize(move), toward), minToward) << what << " " << bone;
    // The axis is perpendicular to the lower limb.
    const glm::vec3 lower = j->limbEnd - glm::vec3(worldTransforms(m, restPose(m))[j->node][3]);
    EXPECT_LT(std::abs(glm::dot(glm::normalize(lower), j->worldAxis)), 1e-3f) << what << " " << bone;
  }
}

// The same skeleton with every joint's rest rotation turned at random and the offsets turned back,
// so that the joints stand where they stood: the frames differ, the body does not.
Model withRandomFrames(const std::vector<test::BoneSpec>& spec, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> n;
  std::map<std::string, glm::quat> rest, world;
  std::vector<test::BoneSpec> turned = spec;
  for (auto& b : turned) {
    const glm::quat r = glm::normalize(glm::quat(n(rng), n(rng), n(rng), n(rng)));
    const glm::quat parentWorld = b.parent.empty() ? glm::quat(1, 0, 0, 0) : world.at(b.parent);
    b.offset = glm::inverse(parentWorld) * b.offset;  // the spec's offsets are world offsets (identity rests)
    rest[b.name] = r;
    world[b.name] = parentWorld * r;
  }
  return test::buildSkeleton(turned, rest);  // offsets in each parent's (turned) frame
}

TEST(HumanoidLimits, GeneratedHumanoidsInEveryConventionAndPose) {
  for (Convention c : {Convention::Mixamo, Convention::Cmu, Convention::Blender})
    for (float armDegrees : {0.0f, 45.0f}) {
      const std::string what = "convention " + std::to_string(static_cast<int>(c)) + " arms " + std::to_string(armDegrees);
      const auto spec = test::humanoidSpec(c, armDegrees);
      const Model plain = test::buildSkeleton(spec), turned = withRandomFrames(spec, 5 + static_cast<int>(c));
      const HumanoidLimits a = inferHumanoidLimits(plain), b = inferHumanoidLimits(turned);
      EXPECT_EQ(a.facing.front, glm::vec3(0, 0, 1)) << what;  // the left side is +x
      expectHinges(plain, a, what, 0.8f);
      expectHinges(turned, b, what + " turned frames", 0.8f);
      EXPECT_EQ(a.joints.size(), 10u) << what;  // 4 hinges, 6 cones
      EXPECT_TRUE(a.skipped.empty()) << what << ": " << a.skipped[0];
      for (const auto& j : a.joints) {
        const InferredLimit* k = find(b, j.bone);
        ASSERT_NE(k, nullptr) << what << " " << j.bone;
        // Straight limbs: the axis from the facing; the same world axis whatever the frames.
        if (j.hinge) {
          EXPECT_EQ(j.hingeFrom, HingeAxisFrom::Facing) << what << " " << j.bone;
        }
        EXPECT_LT(glm::length(j.worldAxis - k->worldAxis), 1e-4f) << what << " " << j.bone;
      }
      // A T-pose's left forearm lies along +x and flexes toward +z: its hinge is -y.
      if (armDegrees == 0) {
        EXPECT_LT(glm::length(find(a, "leftLowerArm")->worldAxis - glm::vec3(0, -1, 0)), 1e-4f);
      }
      // Shins along -y, knees flex toward -z: the hinge is +x (x turns -y toward -z).
      EXPECT_LT(glm::length(find(a, "leftLowerLeg")->worldAxis - glm::vec3(1, 0, 0)), 1e-4f) << what;
    }
}

TEST(HumanoidLimits, ARestBendGivesThePlaneAndShiftsTheRange) {
  // Elbows bent 30 degrees forward at rest (forearm toward +z): the hinge is the bend's, a little
  // tilted from the facing's, and 0 to 150 degrees from straight is -30 to 120 from the rest.
  auto spec = test::humanoidSpec(Convention::Blender);
  for (auto& b : spec)
    if (b.role == "leftHand" || b.role == "rightHand") {
      const float side = b.offset.x > 0 ? 1.0f : -1.0f;
      b.offset = 0.25f * glm::vec3(side * std::cos(glm::radians(30.0f)), 0.1f, std::sin(glm::radians(30.0f)));
    }
  const Model m = test::buildSkeleton(spec);
  const HumanoidLimits h = inferHumanoidLimits(m);
  expectHinges(m, h, "bent elbows", 0.5f);
  const InferredLimit* elbow = find(h, "leftLowerArm");
  EXPECT_EQ(elbow->hingeFrom, HingeAxisFrom::RestBend);
  const glm::vec3 upper(1, 0, 0), lower = glm::normalize(glm::vec3(std::cos(glm::radians(30.0f)), 0.1f, std::sin(glm::radians(30.0f))));
  // Flexion goes on with the bend: about upper x lower.
  EXPECT_LT(glm::length(elbow->worldAxis - glm::normalize(glm::cross(upper, lower))), 1e-4f);
  EXPECT_NEAR(glm::degrees(elbow->restFlexion), glm::degrees(std::acos(glm::dot(upper, lower))), 1e-2f);
  EXPECT_NEAR(glm::degrees(elbow->limit.maxAngle), 150 - glm::degrees(elbow->restFlexion), 1e-2f);

  // Bent backward (hyper-extended) at rest: the same plane, flexion the other way round.
  for (auto& b : spec)
    if (b.role == "leftHand") b.offset.z = -b.offset.z;
  const Model back = test::buildSkeleton(spec);
  const HumanoidLimits hb = inferHumanoidLimits(back);
  const InferredLimit* hyper = find(hb, "leftLowerArm");
  ASSERT_NE(hyper, nullptr);
  EXPECT_EQ(hyper->hingeFrom, HingeAxisFrom::RestBend);
  EXPECT_LT(hyper->restFlexion, glm::radians(-20.0f));
  EXPECT_EQ(hyper->limit.minAngle, 0.0f);  // the rest is past the 5 degrees allowed, and allowed
  expectHinges(back, hb, "hyper-extended elbow", 0.5f);
}

TEST(HumanoidLimits, TheLargeRig) {
  const Model m = makeLargeRig(LargeRigShape::kMinVertices);
  const HumanoidLimits h = inferHumanoidLimits(m);
  EXPECT_EQ(h.facing.source, FacingSource::HumanoidBones);
  EXPECT_GT(glm::dot(h.facing.front, glm::vec3(0, 0, 1)), 0.99f);  // it faces +z
  expectHinges(m, h, "large rig", 0.8f);
  EXPECT_NE(find(h, "leftHand"), nullptr);
  EXPECT_NE(find(h, "rightUpperLeg"), nullptr);
  // The other generated rigs are no humanoids: nothing to limit.
  EXPECT_TRUE(inferHumanoidLimits(makeCandyWrapperRig()).limits.empty());
  EXPECT_TRUE(inferHumanoidLimits(makeEightInfluenceRig()).limits.empty());
}

Model load(const std::string& path) {
  Warnings w;
  auto m = importGltf(path, w);
  EXPECT_TRUE(m.ok()) << path;
  return m.ok() ? std::move(*m) : Model{};
}

TEST(HumanoidLimits, Godette) {
  // VRM 0.x: faces -z, identity rest rotations, a T-pose with straight arms and knees bent 9 degrees.
  const Model m = load(test::realWorldDir() + "/Godette/Godette_vrm_v4.vrm");
  const HumanoidLimits h = inferHumanoidLimits(m);
  EXPECT_GT(glm::dot(h.facing.front, glm::vec3(0, 0, -1)), 0.99f);
  expectHinges(m, h, "Godette", 0.8f);
  EXPECT_EQ(find(h, "leftLowerArm")->hingeFrom, HingeAxisFrom::Facing);
  EXPECT_EQ(find(h, "leftLowerLeg")->hingeFrom, HingeAxisFrom::RestBend);
  EXPECT_GT(std::abs(find(h, "leftLowerArm")->worldAxis.y), 0.99f);  // arms along x flexing toward -z
  EXPECT_GT(std::abs(find(h, "rightLowerLeg")->worldAxis.x), 0.9f);
  // Bending 60 degrees from the rest itself (the limbs are nearly straight there).
  for (const char* bone : {"leftLowerArm", "rightLowerArm", "leftLowerLeg", "rightLowerLeg"}) {
    const InferredLimit* j = find(h, bone);
    const glm::vec3 move = hingeMove(m, j->node, j->limbEnd, j->limit, 0, 60);
    EXPECT_GT(glm::dot(glm::normalize(move), j->bone.find("Leg") != std::string::npos ? -h.facing.front : h.facing.front), 0.7f)
        << bone;
  }
  EXPECT_EQ(h.joints.size(), 10u);
}

TEST(HumanoidLimits, LumberjackRigifyBonesBendAboutTheirX) {
  // Rigify's DEF bones, renamed by Sketchfab ("DEF-shin.L_025"), in a rest pose that is an
  // animation's frame (one knee past 90 degrees); the arms hang off the chest's ORG chain, not the
  // hips', so they are found by their names. Blender bends such bones about their local x.
  const Model m = load(test::realWorldDir() + "/Lumberjack/lumberjack.glb");
  const HumanoidLimits h = inferHumanoidLimits(m);
  expectHinges(m, h, "Lumberjack", 0.2f);
  for (const char* bone : {"leftLowerArm", "rightLowerArm", "leftLowerLeg", "rightLowerLeg"}) {
    const InferredLimit* j = find(h, bone);
    EXPECT_GT(std::abs(j->limit.axis.x), 0.999f) << bone;
    EXPECT_EQ(j->hingeFrom, HingeAxisFrom::RestBend) << bone;
    EXPECT_EQ(j->byNames, std::string(bone).find("Arm") != std::string::npos) << bone;
  }
  EXPECT_EQ(m.nodes[find(h, "leftLowerLeg")->node].name, "DEF-shin.L_025");
  EXPECT_EQ(m.nodes[find(h, "rightLowerArm")->node].name, "DEF-forearm.R_039");
  EXPECT_GT(glm::degrees(find(h, "leftLowerLeg")->restFlexion), 100);  // it sits on that knee
  // Cones on the bones' own line: +y in Blender.
  for (const char* bone : {"leftUpperLeg", "rightUpperArm"}) EXPECT_GT(find(h, bone)->limit.axis.y, 0.999f) << bone;
}

TEST(HumanoidLimits, RobotExpressive) {
  // An idle rest pose (knees bent 41 degrees), feet that are IK targets under the root (not below
  // the knees), forearms ending in palms (its "Hand.L" is a mesh node).
  const Model m = load(test::assetsDir() + "/RobotExpressive/RobotExpressive.glb");
  const HumanoidLimits h = inferHumanoidLimits(m);
  expectHinges(m, h, "RobotExpressive", 0.7f);
  EXPECT_NEAR(glm::degrees(find(h, "leftLowerLeg")->restFlexion), 41, 1);
  EXPECT_GT(std::abs(find(h, "leftLowerLeg")->limit.axis.x), 0.999f);
  EXPECT_EQ(find(h, "leftHand"), nullptr);
}

TEST(HumanoidLimits, EverySharedModelGivesValidLimitsOrNone) {
  // CesiumMan ("leg_joint_L_1"), RiggedFigure and BrainStem (unnamed joints) name no humanoid bone
  // matchHumanoid knows: no limits, and nothing invalid anywhere.
  for (const std::string& f : test::sharedModelFiles()) {
    // The same rigs again (separate-file and Draco copies): time under the sanitizers better spent elsewhere.
    if (f.find("/glTF/") != std::string::npos || f.find("BrainStemDraco") != std::string::npos) continue;
    Warnings w;
    auto m = importGltf(f, w);
    if (!m) continue;  // the loader's own tests cover files it refuses
    const HumanoidLimits h = inferHumanoidLimits(*m);
    for (const auto& [node, limit] : h.limits.entries()) {
      EXPECT_FALSE(invalidLimit(limit)) << f << " node " << node;
      EXPECT_TRUE(withinLimit(limit, m->nodes[node].rest.rotation, m->nodes[node].rest.rotation)) << f << " node " << node;
    }
    if (f.find("CesiumMan") != std::string::npos || f.find("BrainStem") != std::string::npos) {
      EXPECT_TRUE(h.joints.empty()) << f;
    }
  }
}

TEST(HumanoidLimits, TwoBoneWithTheInferredElbowOnGodette) {
  // The solver with the inferred limits on a real avatar: targets all round the shoulder, the
  // elbow never bends backward, the wrist reaches what the limb can reach.
  const Model m = load(test::realWorldDir() + "/Godette/Godette_vrm_v4.vrm");
  const HumanoidLimits h = inferHumanoidLimits(m);
  const HumanoidMatch match = matchHumanoid(m);
  const int hand = match.nodeOf("leftHand"), elbow = match.nodeOf("leftLowerArm"), shoulder = match.nodeOf("leftUpperArm");
  ASSERT_EQ(m.nodes[hand].parent, elbow);
  ASSERT_EQ(m.nodes[elbow].parent, shoulder);
  const auto rest = worldTransforms(m, restPose(m));
  auto at = [](const std::vector<glm::mat4>& w, int n) { return glm::vec3(w[n][3]); };
  const float upper = glm::length(at(rest, elbow) - at(rest, shoulder)), lower = glm::length(at(rest, hand) - at(rest, elbow));
  const JointLimit& hinge = *h.limits.find(elbow);
  std::mt19937 rng(29);
  std::normal_distribution<float> n;
  std::uniform_real_distribution<float> reach(0.5f, 0.98f);
  int reached = 0;
  for (int i = 0; i < 100; ++i) {
    const glm::vec3 dir = glm::normalize(glm::vec3(n(rng), n(rng), n(rng)));
    const glm::vec3 target = at(rest, shoulder) + reach(rng) * (upper + lower) * dir;
    Pose pose = restPose(m);
    TwoBoneOptions opt;
    opt.limits = &h.limits;
    opt.pole = at(rest, shoulder) + glm::vec3(0, -0.3f, 0.3f);  // elbow down and back (she faces -z)
    auto r = solveTwoBone(m, pose, hand, target, opt);
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE(withinLimit(hinge, m.nodes[elbow].rest.rotation, pose.local[elbow].rotation)) << i;
    reached += r->distance < 1e-4f * (upper + lower);
  }
  EXPECT_EQ(reached, 100);  // 0.5 of the chain and more is within the hinge's reach
}

}  // namespace
}  // namespace skin
