// Retargeting on skeletons built in code: a rig onto a copy of itself, a T-pose onto an A-pose
// with other names and size, a rig turned about (Z-up nodes, facing -Z), root motion scaled by
// leg length with the feet on the ground, foot skating that a wrong map shows, and the errors.
// Each check plays the produced clip through the ordinary sampler (applyAnimation), so what is
// measured is what a player shows, not the solver's own bookkeeping.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <glm/gtc/quaternion.hpp>

#include "common/skeletons.h"
#include "core/anim/sample.h"
#include "core/motion/humanoid.h"
#include "core/motion/joint_map.h"
#include "core/motion/retarget.h"
#include "core/rig/pose.h"

namespace skin {
namespace {

using test::Convention;

std::vector<glm::mat4> worldAt(const Model& m, const Animation& a, float t) {
  Pose p = restPose(m);
  applyAnimation(m, a, t, p);
  return worldTransforms(m, p);
}

glm::vec3 at(const std::vector<glm::mat4>& w, int n) { return glm::vec3(w[n][3]); }

double angleDeg(glm::vec3 a, glm::vec3 b) {
  const double c = glm::dot(glm::normalize(a), glm::normalize(b));
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

int node(const Model& m, const std::string& name) { return findJointNode(m, name); }

// Source and target limb bones (joint, child) by humanoid bone.
struct Limb {
  const char* bone;
  const char* child;
};
const Limb kLimbs[] = {{"leftUpperArm", "leftLowerArm"}, {"leftLowerArm", "leftHand"},   {"rightUpperArm", "rightLowerArm"},
                       {"rightLowerArm", "rightHand"},   {"leftUpperLeg", "leftLowerLeg"}, {"leftLowerLeg", "leftFoot"},
                       {"rightUpperLeg", "rightLowerLeg"}, {"rightLowerLeg", "rightFoot"}, {"spine", "chest"}, {"upperChest", "neck"}};

// Largest angle over the clip's keys between G x the source's limb directions and the target's.
double worstLimbAngle(const Model& src, const Animation& motion, const Model& dst, const Animation& clip,
                      glm::quat G = glm::quat(1, 0, 0, 0)) {
  const HumanoidMatch hs = matchHumanoid(src), ht = matchHumanoid(dst);
  double worst = 0;
  const auto& times = clip.samplers[0].times;
  for (size_t k = 0; k < times.size(); k += 3) {
    const auto ws = worldAt(src, motion, motion.start + times[k]), wt = worldAt(dst, clip, times[k]);
    for (const Limb& l : kLimbs) {
      const glm::vec3 ds = at(ws, hs.nodeOf(l.child)) - at(ws, hs.nodeOf(l.bone));
      const glm::vec3 dt = at(wt, ht.nodeOf(l.child)) - at(wt, ht.nodeOf(l.bone));
      worst = std::max(worst, angleDeg(G * ds, dt));
    }
  }
  return worst;
}

TEST(Retarget, OntoACopyOfItself) {
  const auto spec = test::humanoidSpec(Convention::Mixamo);
  const Model m = test::buildSkeleton(spec);
  const Animation motion = test::walk(m, spec);
  auto r = retarget(m, motion, m, autoMap(m, m));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_LT(r->report.limbMeanDeg, 0.01);
  EXPECT_LT(r->report.limbMaxDeg, 0.05);
  EXPECT_NEAR(r->report.scale, 1.0, 1e-6);
  // Played back: every node where the source has it, relative to the hips; the hips' horizontal
  // path the source's.
  const int hips = node(m, "mixamorig:Hips");
  for (float t : {0.0f, 0.3f, 0.55f, 1.0f}) {
    const auto ws = worldAt(m, motion, t), wt = worldAt(m, r->clip, t);
    for (size_t n = 0; n < m.nodes.size(); ++n)
      EXPECT_LT(glm::length((at(wt, n) - at(wt, hips)) - (at(ws, n) - at(ws, hips))), 1e-4f) << m.nodes[n].name << " t=" << t;
    EXPECT_NEAR(at(wt, hips).x, at(ws, hips).x, 1e-4f);
    EXPECT_NEAR(at(wt, hips).z, at(ws, hips).z, 1e-4f);
  }
}

TEST(Retarget, ClipShape) {
  const auto spec = test::humanoidSpec(Convention::Cmu);
  const Model src = test::buildSkeleton(spec);
  const Model dst = test::humanoid(Convention::Blender, 30);
  const Animation motion = test::walk(src, spec);
  RetargetOptions o;
  o.fps = 10;
  auto r = retarget(src, motion, dst, autoMap(src, dst), o);
  ASSERT_TRUE(r) << r.error().message;
  const Animation& c = r->clip;
  EXPECT_EQ(c.name, "walk");
  EXPECT_EQ(c.fileIndex, -1);
  EXPECT_TRUE(c.edited);
  EXPECT_FLOAT_EQ(c.end, 1.0f);
  EXPECT_EQ(r->report.frames, 11);
  int rotations = 0, translations = 0;
  for (const AnimChannel& ch : c.channels) {
    const AnimSampler& s = c.samplers[ch.sampler];
    EXPECT_EQ(s.interpolation, Interpolation::Linear);
    EXPECT_EQ(s.times.size(), 11u);
    EXPECT_EQ(s.values.size(), 11u * s.width);
    rotations += ch.path == AnimPath::Rotation;
    if (ch.path == AnimPath::Translation) {
      ++translations;
      EXPECT_EQ(dst.nodes[ch.node].name, "pelvis");
    }
  }
  EXPECT_EQ(rotations, static_cast<int>(humanoidBones().size()));
  EXPECT_EQ(translations, 1);
  // The report's last two lines, as scripts read them.
  const std::string text = formatReport(r->report);
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_EQ(lines[lines.size() - 2].rfind("limb direction error: mean ", 0), 0u) << text;
  EXPECT_NE(lines[lines.size() - 2].find(" deg, max "), std::string::npos) << text;
  EXPECT_EQ(lines.back().rfind("foot skating: ", 0), 0u) << text;
  EXPECT_NE(lines.back().find(" leg lengths per second"), std::string::npos) << text;
}

TEST(Retarget, TPoseOntoAPoseOfOtherNamesAndSize) {
  const auto spec = test::humanoidSpec(Convention::Cmu, 0);  // T-pose
  const Model src = test::buildSkeleton(spec);
  const Model dst = test::humanoid(Convention::Blender, 45, 0.5f);  // A-pose, half the size
  const Animation motion = test::walk(src, spec);
  auto r = retarget(src, motion, dst, autoMap(src, dst));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_LT(worstLimbAngle(src, motion, dst, r->clip), 0.05);
  EXPECT_LT(r->report.limbMaxDeg, 0.05);
  EXPECT_NEAR(r->report.scale, 0.5, 1e-4);

  // A source that holds its T-pose: the A-posed arms come up level.
  Animation still;
  still.name = "still";
  still.samplers.push_back({Interpolation::Linear, {0, 1}, {0, 1, 0, 0, 1, 0}, 3});
  still.channels.push_back({node(src, "Hips"), AnimPath::Translation, 0});
  still.end = 1;
  auto s = retarget(src, still, dst, autoMap(src, dst));
  ASSERT_TRUE(s) << s.error().message;
  const auto w = worldAt(dst, s->clip, 0.5f);
  for (auto [upper, lower, x] : {std::tuple{"upper_arm.L", "forearm.L", 1.0f}, std::tuple{"upper_arm.R", "forearm.R", -1.0f},
                                 std::tuple{"forearm.L", "hand.L", 1.0f}})
    EXPECT_LT(angleDeg(at(w, node(dst, lower)) - at(w, node(dst, upper)), glm::vec3(x, 0, 0)), 0.05) << upper;
  // ...and at rest the A-pose was 45 degrees down.
  const auto rest = worldTransforms(dst, restPose(dst));
  EXPECT_NEAR(angleDeg(at(rest, node(dst, "forearm.L")) - at(rest, node(dst, "upper_arm.L")), glm::vec3(1, 0, 0)), 45, 0.01);
}

// The Mixamo body under a node that turns Z-up into Y-up (the skeleton authored Z-up, as
// CesiumMan's COLLADA rig is) and, with `turned`, facing -Z instead of +Z.
Model zUpRig(bool turned) {
  const glm::quat zToY = glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0));
  const glm::quat turn = turned ? glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0)) : glm::quat(1, 0, 0, 0);
  auto spec = test::humanoidSpec(Convention::Mixamo);
  for (auto& b : spec) b.offset = glm::inverse(zToY) * b.offset;
  spec.front().parent = "Z_UP";
  spec.insert(spec.begin(), test::BoneSpec{"Z_UP", "", {0, 0, 0}, ""});
  return test::buildSkeleton(spec, {{"Z_UP", turn * zToY}});
}

TEST(Retarget, WorldFramesAlignedZUpAndFacingBack) {
  const auto spec = test::humanoidSpec(Convention::Cmu);
  const Model src = test::buildSkeleton(spec);
  const Animation motion = test::walk(src, spec);
  for (bool turned : {false, true}) {
    const Model dst = zUpRig(turned);
    auto r = retarget(src, motion, dst, autoMap(src, dst));
    ASSERT_TRUE(r) << r.error().message;
    const glm::quat G = turned ? glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0)) : glm::quat(1, 0, 0, 0);
    EXPECT_LT(worstLimbAngle(src, motion, dst, r->clip, G), 0.05) << "turned " << turned;
    // Walking toward the source's +Z is walking toward the target's front.
    const int hips = node(dst, "mixamorig:Hips");
    const float dz = at(worldAt(dst, r->clip, 1), hips).z - at(worldAt(dst, r->clip, 0), hips).z;
    EXPECT_NEAR(dz, turned ? -1.0f : 1.0f, 1e-3f);
    // The head stays up.
    const auto w = worldAt(dst, r->clip, 0.5f);
    EXPECT_GT(at(w, node(dst, "mixamorig:Head")).y - at(w, hips).y, 0.3f);
  }
}

TEST(Retarget, RootMotionScaledByLegLengthFeetOnTheGround) {
  const auto spec = test::humanoidSpec(Convention::Cmu, 0, 10);  // in centimetre-like units
  const Model src = test::buildSkeleton(spec);
  const Model dst = test::humanoid(Convention::Mixamo, 20, 1.7f);
  const Animation motion = test::walk(src, spec, 10.0f);
  auto r = retarget(src, motion, dst, autoMap(src, dst));
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_NEAR(r->report.scale, 0.17, 1e-4);
  const int hips = node(dst, "mixamorig:Hips");
  const float dz = at(worldAt(dst, r->clip, 1), hips).z - at(worldAt(dst, r->clip, 0), hips).z;
  EXPECT_NEAR(dz, 1.7f, 1e-3f);  // 10 source units at 0.17
  // The lowest the target's feet get is where they stand at rest.
  const auto rest = worldTransforms(dst, restPose(dst));
  float restLow = 1e9f, low = 1e9f;
  const char* feet[] = {"mixamorig:LeftFoot", "mixamorig:RightFoot", "mixamorig:LeftToeBase", "mixamorig:RightToeBase"};
  for (const char* f : feet) restLow = std::min(restLow, at(rest, node(dst, f)).y);
  for (float t : r->clip.samplers[0].times) {
    const auto w = worldAt(dst, r->clip, t);
    for (const char* f : feet) low = std::min(low, at(w, node(dst, f)).y);
  }
  EXPECT_NEAR(low, restLow, 2e-3f);
  // A given scale is used as it is.
  RetargetOptions o;
  o.scale = 0.5;
  auto g = retarget(src, motion, dst, autoMap(src, dst), o);
  ASSERT_TRUE(g);
  EXPECT_NEAR(at(worldAt(dst, g->clip, 1), hips).z - at(worldAt(dst, g->clip, 0), hips).z, 5.0f, 1e-3f);
}

// A source standing on its feet, waving its arms.
Animation wave(const Model& src, const std::vector<test::BoneSpec>& spec) {
  Animation a = test::walk(src, spec, 0);
  std::erase_if(a.channels, [&](const AnimChannel& c) {
    const std::string& n = src.nodes[c.node].name;
    return !(n.find("Shoulder") != std::string::npos || n.find("Elbow") != std::string::npos);
  });
  a.name = "wave";
  return a;
}

TEST(Retarget, FootSkatingShowsAWrongMap) {
  const auto spec = test::humanoidSpec(Convention::Cmu);
  const Model src = test::buildSkeleton(spec);
  const Model dst = test::humanoid(Convention::Mixamo, 30);
  const Animation motion = wave(src, spec);
  JointMap map = autoMap(src, dst);
  auto good = retarget(src, motion, dst, map);
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_GT(good->report.plantedFrames, 40);  // both feet, nearly every frame
  EXPECT_LT(good->report.footSkating, 1e-3);
  // The target's thighs driven by the waving upper arms: its feet swing while the source's stand.
  for (auto& e : map.entries) {
    if (e.bone == "leftUpperLeg") e.source = "LeftShoulder";
    if (e.bone == "rightUpperLeg") e.source = "RightShoulder";
  }
  std::erase_if(map.entries, [](const JointMapEntry& e) { return e.bone == "leftUpperArm" || e.bone == "rightUpperArm"; });
  auto bad = retarget(src, motion, dst, map);
  ASSERT_TRUE(bad) << bad.error().message;
  EXPECT_GT(bad->report.footSkating, 0.1);
}

TEST(Retarget, UnmappedJointsKeepTheirRest) {
  const auto spec = test::humanoidSpec(Convention::Cmu);
  const Model src = test::buildSkeleton(spec);
  const Model dst = test::humanoid(Convention::Mixamo);
  JointMap map = autoMap(src, dst);
  std::erase_if(map.entries, [](const JointMapEntry& e) { return e.bone == "leftLowerArm" || e.bone == "neck"; });
  auto r = retarget(src, test::walk(src, spec), dst, map);
  ASSERT_TRUE(r) << r.error().message;
  for (const AnimChannel& c : r->clip.channels) {
    EXPECT_NE(dst.nodes[c.node].name, "mixamorig:LeftForeArm");
    EXPECT_NE(dst.nodes[c.node].name, "mixamorig:Neck");
  }
}

TEST(Retarget, Errors) {
  const auto spec = test::humanoidSpec(Convention::Cmu);
  const Model src = test::buildSkeleton(spec);
  const Model dst = test::humanoid(Convention::Mixamo);
  const Animation motion = test::walk(src, spec);
  JointMap bad = autoMap(src, dst);
  bad.entries.push_back({"", "Tail", "mixamorig:Tail", 1});
  auto r = retarget(src, motion, dst, bad);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("'Tail'"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("'mixamorig:Tail'"), std::string::npos) << r.error().message;
  RetargetOptions o;
  o.skin = 3;
  auto s = retarget(src, motion, dst, autoMap(src, dst), o);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("skin 3"), std::string::npos) << s.error().message;
  auto e = retarget(src, motion, dst, JointMap{});
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("no joint is mapped"), std::string::npos) << e.error().message;
  o = {};
  o.fps = -1;
  EXPECT_FALSE(retarget(src, motion, dst, autoMap(src, dst), o));
  o.fps = 1e9;
  EXPECT_FALSE(retarget(src, motion, dst, autoMap(src, dst), o));
}

}  // namespace
}  // namespace skin
