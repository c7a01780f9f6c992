// X-mirror pairing (issue 10): side markers anywhere in a name as a token, the fallback by bind
// position, centre joints versus sided joints without a partner, the axis detected from the bind
// pose; on every shared model, each paired joint's mirrored bind position is its partner's.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "core/gltf/import.h"
#include "core/paint/mirror.h"
#include "test_paths.h"

namespace skin {
namespace {

namespace fs = std::filesystem;
using Kind = paint::JointMirror::Kind;

TEST(MirrorNames, SideMarkersAnywhereAsTokens) {
  EXPECT_EQ(paint::mirroredName("leg_joint_L_2"), "leg_joint_R_2");
  EXPECT_EQ(paint::mirroredName("leg_joint_R_2"), "leg_joint_L_2");
  EXPECT_EQ(paint::mirroredName("thigh.l_Armature"), "thigh.r_Armature");
  EXPECT_EQ(paint::mirroredName("Skeleton_arm_joint_L__4_"), "Skeleton_arm_joint_R__4_");
  EXPECT_EQ(paint::mirroredName("Hand.L"), "Hand.R");
  EXPECT_EQ(paint::mirroredName("hand.r"), "hand.l");
  EXPECT_EQ(paint::mirroredName("L_arm"), "R_arm");
  EXPECT_EQ(paint::mirroredName("arm-R"), "arm-L");
  EXPECT_EQ(paint::mirroredName("Bip01 L Thigh"), "Bip01 R Thigh");
  EXPECT_EQ(paint::mirroredName("LeftArm"), "RightArm");
  EXPECT_EQ(paint::mirroredName("leftArm"), "rightArm");
  EXPECT_EQ(paint::mirroredName("armLeft"), "armRight");
  EXPECT_EQ(paint::mirroredName("mixamorig:LeftHand"), "mixamorig:RightHand");
  EXPECT_EQ(paint::mirroredName("mixamorig:RightHandIndex1"), "mixamorig:LeftHandIndex1");
  EXPECT_EQ(paint::mirroredName("b_LeftUpperArm_09"), "b_RightUpperArm_09");
  EXPECT_EQ(paint::mirroredName("upper_left_arm"), "upper_right_arm");
  EXPECT_EQ(paint::mirroredName("LEFT_HAND"), "RIGHT_HAND");
  EXPECT_EQ(paint::mirroredName("Arm_Right"), "Arm_Left");
  EXPECT_EQ(paint::mirroredName("L_arm_L"), "R_arm_R");  // every marker of the side
  EXPECT_EQ(paint::sideOf("leg_joint_L_2"), paint::Side::Left);
  EXPECT_EQ(paint::sideOf("thigh.r_Armature"), paint::Side::Right);
  EXPECT_EQ(paint::sideOf("mixamorig:RightHand"), paint::Side::Right);
}

TEST(MirrorNames, WordsThatOnlyStartWithASideLetterHaveNoSide) {
  for (const char* name : {"Leaf", "Lid", "Spine", "Leftover", "LEFTOVER", "Cleft", "Lower", "Root", "Ring1", "Bridge",
                           "Elbow_LR", "L2", "Righteous", "Hips", "", "_", "L_to_R"}) {
    EXPECT_EQ(paint::mirroredName(name), "") << name;
    EXPECT_EQ(paint::sideOf(name), paint::Side::None) << name;
  }
}

// A rig of named joints at given bind positions, each a child of `parent` (-1: a root).
struct RigJoint {
  std::string name;
  glm::vec3 at;
  int parent = -1;
};
Model makeRig(const std::vector<RigJoint>& joints) {
  Model m;
  Skin skin;
  for (size_t j = 0; j < joints.size(); ++j) {
    Node n;
    n.name = joints[j].name;
    n.parent = joints[j].parent;
    m.nodes.push_back(n);
    skin.joints.push_back(static_cast<int>(j));
    skin.inverseBind.push_back(glm::translate(glm::mat4(1.0f), -joints[j].at));
  }
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].parent >= 0) m.nodes[joints[j].parent].children.push_back(static_cast<int>(j));
  m.skins = {skin};
  return m;
}

TEST(MirrorJoints, ByNameThenByPositionAndNeverOntoTheSameSidedJoint) {
  // Spine on the plane x = 0.1 (not the origin), two legs, an arm named for the left only, an
  // arm pair whose names do not pair ("Arm_A"/"Arm_B") and a one-sided joint without a name side.
  const Model m = makeRig({
      {"Spine", {0.1f, 1, 0}},               // 0
      {"Head", {0.1f, 2, 0}, 0},             // 1
      {"leg_joint_L_2", {0.4f, 0, 0}, 0},    // 2
      {"leg_joint_R_2", {-0.2f, 0, 0}, 0},   // 3
      {"Hand.L", {1.1f, 1.5f, 0.3f}, 0},     // 4: its partner would be Hand.R: missing
      {"Arm_A", {0.6f, 1.5f, 0}, 0},         // 5
      {"Arm_B", {-0.4f, 1.5f, 0}, 0},        // 6
      {"Antenna", {0.5f, 2.2f, 0}, 1},       // 7: off the plane, alone
  });
  const auto mj = paint::mirrorJoints(m, m.skins[0], 0);
  EXPECT_NEAR(mj.plane, 0.1f, 1e-5f);
  EXPECT_EQ(mj.pairs, 2);
  ASSERT_EQ(mj.joints.size(), 8u);
  EXPECT_EQ(mj.joints[0].kind, Kind::Centre);
  EXPECT_EQ(mj.joints[0].partner, 0);  // a centre joint paints itself symmetrically
  EXPECT_EQ(mj.joints[1].kind, Kind::Centre);
  EXPECT_EQ(mj.joints[2].kind, Kind::Pair);
  EXPECT_EQ(mj.joints[2].partner, 3);
  EXPECT_TRUE(mj.joints[2].byName);
  EXPECT_EQ(mj.joints[3].partner, 2);
  EXPECT_EQ(mj.joints[4].kind, Kind::Unpaired);  // sided by name, no partner: never itself
  EXPECT_EQ(mj.joints[4].partner, -1);
  EXPECT_EQ(mj.joints[5].partner, 6);  // by bind position
  EXPECT_FALSE(mj.joints[5].byName);
  EXPECT_EQ(mj.joints[6].partner, 5);
  EXPECT_EQ(mj.joints[7].kind, Kind::Unpaired);  // sided by position, no partner
  EXPECT_EQ(mj.joints[7].partner, -1);
  EXPECT_EQ(paint::describeMirror(m, m.skins[0], mj, 2), "Mirror: leg_joint_R_2");
  EXPECT_EQ(paint::describeMirror(m, m.skins[0], mj, 5), "Mirror: Arm_B (by bind position)");
  EXPECT_EQ(paint::describeMirror(m, m.skins[0], mj, 0), "Mirror: centre joint, painted symmetrically on itself");
  EXPECT_EQ(paint::describeMirror(m, m.skins[0], mj, 4), "Mirror: no partner, mirroring skips it");
  EXPECT_EQ(paint::detectMirrorAxis(m, 0), 0);
}

TEST(MirrorJoints, AWrongNamePartnerLosesToTheJointAtTheMirroredPosition) {
  // CesiumMan's arms: Skeleton_arm_joint_L__3_ is the elbow, Skeleton_arm_joint_R__3_ the hand.
  const Model m = makeRig({
      {"torso", {0, 0, 1}},
      {"arm_L__3_", {0, 0.3f, 1}, 0},
      {"arm_L__2_", {0, 0.45f, 0.9f}, 1},
      {"arm_R__2_", {0, -0.3f, 1}, 0},
      {"arm_R__3_", {0, -0.45f, 0.9f}, 3},
  });
  EXPECT_EQ(paint::detectMirrorAxis(m, 0), 1);
  const auto mj = paint::mirrorJoints(m, m.skins[0], 1);
  EXPECT_EQ(mj.joints[1].partner, 3);
  EXPECT_EQ(mj.joints[2].partner, 4);
  EXPECT_EQ(mj.joints[0].kind, Kind::Centre);
}

TEST(MirrorJoints, AChainIsNotMirroredEndToEnd) {
  // Evenly spaced joints along y are symmetric across their middle, but a joint never mirrors
  // its own ancestor: nothing pairs, and the axis falls back to x.
  std::vector<RigJoint> chain;
  for (int i = 0; i < 6; ++i) chain.push_back({"bone" + std::to_string(i), {0, float(i), 0}, i - 1});
  const Model m = makeRig(chain);
  for (int a = 0; a < 3; ++a) EXPECT_EQ(paint::mirrorJoints(m, m.skins[0], a).pairs, 0) << a;
  EXPECT_EQ(paint::detectMirrorAxis(m, 0), 0);
  const auto mj = paint::mirrorJoints(m, m.skins[0], 0);
  for (const auto& j : mj.joints) EXPECT_EQ(j.kind, Kind::Centre);
}

TEST(MirrorJoints, NothingSymmetricFallsBackToX) {
  const Model m = makeRig({{"a", {0, 0, 0}}, {"b", {0.3f, 1.1f, 0.2f}, 0}, {"c", {-0.7f, 0.4f, 0.9f}, 0}, {"d", {0.2f, -0.5f, 1.3f}, 0}});
  EXPECT_EQ(paint::detectMirrorAxis(m, 0), 0);
  EXPECT_EQ(paint::detectMirrorAxis(m, 5), 0);  // no such skin
}

TEST(MirrorJoints, TheAxisFollowsTheSymmetry) {
  for (int axis = 0; axis < 3; ++axis) {
    glm::vec3 side(0.0f), up(0.0f);
    side[axis] = 0.3f;
    up[(axis + 1) % 3] = 1.0f;
    const Model m = makeRig({{"hips", up}, {"thigh.l_Armature", up * 0.5f + side, 0}, {"thigh.r_Armature", up * 0.5f - side, 0}});
    EXPECT_EQ(paint::detectMirrorAxis(m, 0), axis);
  }
}

// Every model file under the shared assets and the real-world files.
std::vector<fs::path> sharedModels() {
  std::vector<fs::path> out;
  for (const auto& f : test::sharedModelFiles()) out.push_back(f);
  return out;
}

TEST(MirrorShared, EveryPairedJointsMirroredBindPositionIsItsPartners) {
  // Verified pairs per skin and the detected axis, by file name.
  const std::map<std::string, std::pair<int, int>> expected = {
      {"BrainStem.glb", {6, 0}},    {"CesiumMan.glb", {7, 1}}, {"CesiumMan.gltf", {7, 1}},
      {"Fox.glb", {7, 0}},          {"RiggedFigure.glb", {7, 0}}, {"RobotExpressive.glb", {18, 0}},
      {"RiggedSimple.glb", {0, 0}}, {"SimpleSkin.gltf", {0, 0}},  {"RecursiveSkeletons.glb", {0, 0}},
  };
  const auto files = sharedModels();
  ASSERT_GE(files.size(), 13u) << test::assetsDir() << " and " << test::realWorldDir();
  size_t checked = 0;
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    Warnings w;
    auto model = importGltf(file.string(), w);
    ASSERT_TRUE(model) << model.error().message;
    const auto want = expected.find(file.filename().string());
    for (size_t s = 0; s < model->skins.size(); ++s) {
      SCOPED_TRACE("skin " + std::to_string(s));
      const Skin& skin = model->skins[s];
      const int axis = paint::detectMirrorAxis(*model, static_cast<int>(s));
      const auto mj = paint::mirrorJoints(*model, skin, axis);
      if (want != expected.end()) {
        EXPECT_EQ(mj.pairs, want->second.first);
        EXPECT_EQ(axis, want->second.second);
      }
      const auto at = paint::bindPositions(skin);
      ASSERT_EQ(mj.joints.size(), skin.joints.size());
      for (size_t j = 0; j < skin.joints.size(); ++j) {
        const auto& jm = mj.joints[j];
        const std::string name = model->nodes[skin.joints[j]].name;
        switch (jm.kind) {
          case Kind::Pair: {
            ASSERT_GE(jm.partner, 0);
            ASSERT_NE(jm.partner, static_cast<int>(j)) << name << ": a sided joint mirrored onto itself";
            EXPECT_EQ(mj.joints[jm.partner].partner, static_cast<int>(j)) << name;
            glm::vec3 mirrored = at[j];
            mirrored[axis] = 2 * mj.plane - mirrored[axis];
            EXPECT_LE(glm::length(mirrored - at[jm.partner]), 0.015f * mj.size)
                << name << " and " << model->nodes[skin.joints[jm.partner]].name;
            // Two joints named for the same side never pair.
            const auto a = paint::sideOf(name), b = paint::sideOf(model->nodes[skin.joints[jm.partner]].name);
            if (a != paint::Side::None) {
              EXPECT_NE(a, b) << name;
            }
            ++checked;
            break;
          }
          case Kind::Centre:
            EXPECT_EQ(jm.partner, static_cast<int>(j));
            EXPECT_EQ(paint::sideOf(name), paint::Side::None) << name;
            EXPECT_LE(std::abs(at[j][axis] - mj.plane), mj.tolerance) << name;
            break;
          case Kind::Unpaired:
            EXPECT_EQ(jm.partner, -1);
            break;
        }
      }
    }
  }
  EXPECT_GE(checked, 2u * (6 + 7 + 7 + 7 + 7 + 18 + 18));
}

TEST(MirrorShared, CesiumManMirrorsAcrossYAndPairsEveryLimb) {
  Warnings w;
  auto model = importGltf(test::assetsDir() + "/CesiumMan/CesiumMan.glb", w);
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_EQ(paint::detectMirrorAxis(*model, 0), 1);
  const Skin& skin = model->skins[0];
  const auto mj = paint::mirrorJoints(*model, skin, 1);
  EXPECT_NEAR(mj.plane, 0.005f, 1e-4f);  // the skeleton's own centre (its mesh is symmetric about y = 0)
  auto partnerOf = [&](const std::string& name) -> std::string {
    for (size_t j = 0; j < skin.joints.size(); ++j)
      if (model->nodes[skin.joints[j]].name == name)
        return mj.joints[j].partner < 0 ? "(none)" : model->nodes[skin.joints[mj.joints[j].partner]].name;
    return "(missing)";
  };
  EXPECT_EQ(partnerOf("leg_joint_L_2"), "leg_joint_R_2");
  EXPECT_EQ(partnerOf("leg_joint_R_5"), "leg_joint_L_5");
  // The arms' names do not match their places: the elbow L__3_ mirrors the elbow R__2_.
  EXPECT_EQ(partnerOf("Skeleton_arm_joint_L__4_"), "Skeleton_arm_joint_R");
  EXPECT_EQ(partnerOf("Skeleton_arm_joint_L__3_"), "Skeleton_arm_joint_R__2_");
  EXPECT_EQ(partnerOf("Skeleton_arm_joint_L__2_"), "Skeleton_arm_joint_R__3_");
  EXPECT_EQ(partnerOf("torso_joint_3"), "torso_joint_3");  // centre
}

}  // namespace
}  // namespace skin
