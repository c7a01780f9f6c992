// Humanoid bones found by name and structure across rig conventions, the automatic joint map
// onto the shared rigs, and joint map files: round trip, partial overrides, errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "common/skeletons.h"
#include "core/gltf/import.h"
#include "core/motion/humanoid.h"
#include "core/motion/joint_map.h"
#include "test_paths.h"

namespace skin {
namespace {

using test::Convention;

std::string best(const std::string& name) {
  auto c = boneCandidates(name);
  return c.empty() ? "" : c[0].bone;
}

bool offers(const std::string& name, const std::string& bone) {
  for (const auto& c : boneCandidates(name))
    if (c.bone == bone) return true;
  return false;
}

TEST(HumanoidNames, Conventions) {
  // Mixamo (and Ready Player Me / MotionBuilder without the prefix).
  EXPECT_EQ(best("mixamorig:Hips"), "hips");
  EXPECT_EQ(best("mixamorig1:LeftUpLeg"), "leftUpperLeg");
  EXPECT_EQ(best("mixamorig:RightLeg"), "rightLowerLeg");
  EXPECT_EQ(best("LeftFoot"), "leftFoot");
  EXPECT_EQ(best("mixamorig:LeftToeBase"), "leftToes");
  EXPECT_EQ(best("mixamorig:LeftArm"), "leftUpperArm");
  EXPECT_EQ(best("RightForeArm"), "rightLowerArm");
  EXPECT_EQ(best("mixamorig:LeftHand"), "leftHand");
  EXPECT_EQ(best("mixamorig:Spine1"), "chest");
  EXPECT_EQ(best("mixamorig:Spine2"), "upperChest");
  EXPECT_EQ(best("Armature|mixamorig:Neck"), "neck");
  EXPECT_EQ(best("mixamorig:HeadTop_End"), "");
  EXPECT_EQ(best("mixamorig:LeftHandIndex1"), "");
  // CMU / 3ds Max / MotionBuilder.
  EXPECT_EQ(best("LeftHip"), "leftUpperLeg");
  EXPECT_EQ(best("LHipJoint"), "");
  EXPECT_EQ(best("RightKnee"), "rightLowerLeg");
  EXPECT_EQ(best("LeftAnkle"), "leftFoot");
  EXPECT_EQ(best("RightToe"), "rightToes");
  EXPECT_EQ(best("lowerback"), "spine");
  EXPECT_EQ(best("Chest"), "chest");
  EXPECT_EQ(best("Chest2"), "upperChest");
  EXPECT_EQ(best("LeftCollar"), "leftShoulder");
  EXPECT_EQ(best("LeftElbow"), "leftLowerArm");
  EXPECT_EQ(best("RightWrist"), "rightHand");
  EXPECT_EQ(best("lhand"), "leftHand");  // a glued lower-case side letter
  EXPECT_EQ(best("LeftToe_End"), "");
  // The ambiguous one: both readings offered, structure decides.
  EXPECT_TRUE(offers("LeftShoulder", "leftShoulder"));
  EXPECT_TRUE(offers("LeftShoulder", "leftUpperArm"));
  // Biped.
  EXPECT_EQ(best("Bip01 L Thigh"), "leftUpperLeg");
  EXPECT_EQ(best("Bip01 R Calf"), "rightLowerLeg");
  EXPECT_EQ(best("Bip01 L Clavicle"), "leftShoulder");
  EXPECT_EQ(best("Bip01 Pelvis"), "hips");
  EXPECT_EQ(best("Bip01 R UpperArm"), "rightUpperArm");
  // Blender and rigify, .L/.R and _l/_r (Unreal).
  EXPECT_EQ(best("upper_arm.L"), "leftUpperArm");
  EXPECT_EQ(best("DEF-forearm.R"), "rightLowerArm");
  EXPECT_EQ(best("thigh.L"), "leftUpperLeg");
  EXPECT_EQ(best("shin.R"), "rightLowerLeg");
  EXPECT_EQ(best("foot.L"), "leftFoot");
  EXPECT_EQ(best("thigh_l"), "leftUpperLeg");
  EXPECT_EQ(best("calf_r"), "rightLowerLeg");
  EXPECT_EQ(best("ball_l"), "leftToes");
  EXPECT_EQ(best("upperarm_r"), "rightUpperArm");
  EXPECT_EQ(best("hand_l"), "leftHand");
  // Sketchfab's conversions number every node after the side (Lumberjack's rigify bones); a
  // rigify segment (".001") stays no bone.
  EXPECT_EQ(best("DEF-thigh.L_023"), "leftUpperLeg");
  EXPECT_EQ(best("DEF-forearm.R_039"), "rightLowerArm");
  EXPECT_EQ(best("DEF-thigh.L.001_024"), "");
  EXPECT_EQ(best("Hand_L_2"), "leftHand");
  // RobotExpressive.
  EXPECT_EQ(best("UpperLeg.L"), "leftUpperLeg");
  EXPECT_EQ(best("LowerLeg.R"), "rightLowerLeg");
  EXPECT_EQ(best("UpperArm.R"), "rightUpperArm");
  EXPECT_EQ(best("LowerArm.L"), "leftLowerArm");
  EXPECT_EQ(best("Abdomen"), "spine");
  // Side words at either end, any case; a lone side word names nothing.
  EXPECT_EQ(best("Hand_Left"), "leftHand");
  EXPECT_EQ(best("ArmRight"), "rightUpperArm");
  EXPECT_EQ(best("leftUpperArm"), "leftUpperArm");
  EXPECT_EQ(best("L_Foot"), "leftFoot");
  EXPECT_EQ(best("Left"), "");
  EXPECT_EQ(best(""), "");
  EXPECT_EQ(best("Bone"), "");
}

// Node of a bone in a match, by name.
std::string matched(const Model& m, const HumanoidMatch& h, const std::string& bone) {
  const int n = h.nodeOf(bone);
  return n < 0 ? "" : m.nodes[n].name;
}

TEST(HumanoidMatch, CmuShoulderIsAnUpperArmMixamoShoulderIsAClavicle) {
  const Model cmu = test::humanoid(Convention::Cmu);
  const HumanoidMatch c = matchHumanoid(cmu);
  EXPECT_EQ(matched(cmu, c, "hips"), "Hips");
  EXPECT_EQ(matched(cmu, c, "leftShoulder"), "LeftCollar");
  EXPECT_EQ(matched(cmu, c, "leftUpperArm"), "LeftShoulder");
  EXPECT_EQ(matched(cmu, c, "leftLowerArm"), "LeftElbow");
  EXPECT_EQ(matched(cmu, c, "rightHand"), "RightWrist");
  EXPECT_EQ(matched(cmu, c, "leftUpperLeg"), "LeftHip");
  EXPECT_EQ(matched(cmu, c, "rightToes"), "RightToe");
  EXPECT_EQ(matched(cmu, c, "spine"), "lowerback");
  EXPECT_EQ(matched(cmu, c, "upperChest"), "Chest2");
  const Model mix = test::humanoid(Convention::Mixamo);
  const HumanoidMatch x = matchHumanoid(mix);
  EXPECT_EQ(matched(mix, x, "leftShoulder"), "mixamorig:LeftShoulder");
  EXPECT_EQ(matched(mix, x, "leftUpperArm"), "mixamorig:LeftArm");
  EXPECT_EQ(matched(mix, x, "spine"), "mixamorig:Spine");
  EXPECT_EQ(matched(mix, x, "chest"), "mixamorig:Spine1");
  EXPECT_EQ(matched(mix, x, "rightLowerLeg"), "mixamorig:RightLeg");
  const Model bl = test::humanoid(Convention::Blender);
  const HumanoidMatch b = matchHumanoid(bl);
  EXPECT_EQ(matched(bl, b, "hips"), "pelvis");
  EXPECT_EQ(matched(bl, b, "leftShoulder"), "shoulder.L");
  EXPECT_EQ(matched(bl, b, "leftUpperArm"), "upper_arm.L");
  EXPECT_EQ(matched(bl, b, "rightFoot"), "foot.R");
  for (const auto* m : {&c, &x, &b})
    for (size_t i = 0; i < humanoidBones().size(); ++i) EXPECT_GE(m->node[i], 0) << humanoidBones()[i].name;
}

TEST(HumanoidMatch, WithoutACollarTheShoulderIsTheUpperArm) {
  // "LeftShoulder" -> "LeftElbow" -> "LeftWrist" and nothing above: the unbroken chain wins.
  auto spec = test::humanoidSpec(Convention::Cmu);
  std::erase_if(spec, [](const test::BoneSpec& b) { return b.name == "LeftCollar"; });
  for (auto& b : spec)
    if (b.name == "LeftShoulder") b.parent = "Chest2";
  const Model m = test::buildSkeleton(spec);
  const HumanoidMatch h = matchHumanoid(m);
  EXPECT_EQ(matched(m, h, "leftUpperArm"), "LeftShoulder");
  EXPECT_EQ(matched(m, h, "leftShoulder"), "");
  EXPECT_EQ(matched(m, h, "leftLowerArm"), "LeftElbow");
}

TEST(HumanoidMatch, StructureOverridesAMisplacedName) {
  // A "Hips" joint that the legs do not hang from: the hips are where legs and it meet.
  std::vector<test::BoneSpec> spec = {
      {"Root", "", {0, 1, 0}, ""},        {"Hips", "Root", {0, 0.1f, 0}, ""},     {"Spine", "Hips", {0, 0.2f, 0}, ""},
      {"Head", "Spine", {0, 0.5f, 0}, ""}, {"UpperLeg.L", "Root", {0.1f, 0, 0}, ""}, {"LowerLeg.L", "UpperLeg.L", {0, -0.5f, 0}, ""},
      {"UpperLeg.R", "Root", {-0.1f, 0, 0}, ""}, {"LowerLeg.R", "UpperLeg.R", {0, -0.5f, 0}, ""}};
  const Model m = test::buildSkeleton(spec);
  const HumanoidMatch h = matchHumanoid(m);
  EXPECT_EQ(matched(m, h, "hips"), "Root");
  EXPECT_LT(h.confidence[humanoidBoneIndex("hips")], 1.0f);
  EXPECT_EQ(matched(m, h, "spine"), "Spine");
  EXPECT_EQ(matched(m, h, "leftLowerLeg"), "LowerLeg.L");
}

TEST(HumanoidMatch, BipedLegsHangFromTheSpine) {
  // 3ds Max Biped: "Bip01" above the pelvis, thighs under "Bip01 Spine", clavicles under the neck.
  std::vector<test::BoneSpec> spec = {{"Bip01", "", {0, 1, 0}, ""},
                                      {"Bip01 Pelvis", "Bip01", {0, 0, 0}, ""},
                                      {"Bip01 Spine", "Bip01 Pelvis", {0, 0.1f, 0}, ""},
                                      {"Bip01 Spine1", "Bip01 Spine", {0, 0.15f, 0}, ""},
                                      {"Bip01 Neck", "Bip01 Spine1", {0, 0.3f, 0}, ""},
                                      {"Bip01 Head", "Bip01 Neck", {0, 0.1f, 0}, ""}};
  for (const char* s : {"L", "R"}) {
    const float x = s[0] == 'L' ? 1.0f : -1.0f;
    const std::string p = std::string("Bip01 ") + s + " ";
    spec.push_back({p + "Thigh", "Bip01 Spine", {x * 0.1f, -0.15f, 0}, ""});
    spec.push_back({p + "Calf", p + "Thigh", {0, -0.45f, 0}, ""});
    spec.push_back({p + "Foot", p + "Calf", {0, -0.42f, 0}, ""});
    spec.push_back({p + "Toe0", p + "Foot", {0, -0.05f, 0.1f}, ""});
    spec.push_back({p + "Clavicle", "Bip01 Neck", {x * 0.05f, 0, 0}, ""});
    spec.push_back({p + "UpperArm", p + "Clavicle", {x * 0.15f, 0, 0}, ""});
    spec.push_back({p + "Forearm", p + "UpperArm", {x * 0.3f, 0, 0}, ""});
    spec.push_back({p + "Hand", p + "Forearm", {x * 0.25f, 0, 0}, ""});
  }
  const Model m = test::buildSkeleton(spec);
  const HumanoidMatch h = matchHumanoid(m);
  EXPECT_EQ(matched(m, h, "hips"), "Bip01 Pelvis");
  EXPECT_EQ(matched(m, h, "spine"), "Bip01 Spine");
  EXPECT_EQ(matched(m, h, "chest"), "Bip01 Spine1");
  EXPECT_EQ(matched(m, h, "leftUpperLeg"), "Bip01 L Thigh");
  EXPECT_EQ(matched(m, h, "rightToes"), "Bip01 R Toe0");
  EXPECT_EQ(matched(m, h, "leftShoulder"), "Bip01 L Clavicle");
  EXPECT_EQ(matched(m, h, "rightLowerArm"), "Bip01 R Forearm");
}

TEST(AutoMap, MixamoOntoCmuCoversEveryBone) {
  const Model src = test::humanoid(Convention::Cmu), dst = test::humanoid(Convention::Mixamo, 45);
  const JointMap map = autoMap(src, dst);
  EXPECT_EQ(map.entries.size(), humanoidBones().size());
  for (const auto& e : map.entries) {
    EXPECT_GT(e.confidence, 0.5f) << e.bone;
    if (e.bone == "leftUpperArm") {
      EXPECT_EQ(e.source + ">" + e.target, "LeftShoulder>mixamorig:LeftArm");
    }
    if (e.bone == "leftShoulder") {
      EXPECT_EQ(e.source + ">" + e.target, "LeftCollar>mixamorig:LeftShoulder");
    }
  }
  EXPECT_TRUE(validateJointMap(map, src, dst, "auto"));
}

std::string targetOf(const JointMap& m, const std::string& bone) {
  for (const auto& e : m.entries)
    if (e.bone == bone) return e.target;
  return "";
}

TEST(AutoMap, RobotExpressive) {
  Warnings w;
  auto robot = importGltf(test::assetsDir() + "/RobotExpressive/RobotExpressive.glb", w);
  ASSERT_TRUE(robot) << robot.error().message;
  const JointMap map = autoMap(test::humanoid(Convention::Cmu), *robot);
  // Body carries both legs and the "Hips" joint (a pelvis under it): it is the hips.
  EXPECT_EQ(targetOf(map, "hips"), "Body");
  EXPECT_EQ(targetOf(map, "spine"), "Abdomen");
  EXPECT_EQ(targetOf(map, "head"), "Head");
  for (const char* s : {"L", "R"}) {
    const std::string side = s[0] == 'L' ? "left" : "right";
    EXPECT_EQ(targetOf(map, side + "UpperLeg"), std::string("UpperLeg.") + s);
    EXPECT_EQ(targetOf(map, side + "LowerLeg"), std::string("LowerLeg.") + s);
    EXPECT_EQ(targetOf(map, side + "Foot"), std::string("Foot.") + s);  // an IK target under the root, at the ankle
    EXPECT_EQ(targetOf(map, side + "Shoulder"), std::string("Shoulder.") + s);
    EXPECT_EQ(targetOf(map, side + "UpperArm"), std::string("UpperArm.") + s);
    EXPECT_EQ(targetOf(map, side + "LowerArm"), std::string("LowerArm.") + s);
  }
  // "Foot.L" also names a mesh node: the joint is the one meant.
  const int foot = findJointNode(*robot, "Foot.L");
  ASSERT_GE(foot, 0);
  bool isJoint = false;
  for (int j : robot->skins[0].joints) isJoint |= j == foot;
  EXPECT_TRUE(isJoint);
}

TEST(AutoMap, GodetteTakesTheVrmHumanoidBones) {
  Warnings w;
  auto godette = importGltf(test::realWorldDir() + "/Godette/Godette_vrm_v4.vrm", w);
  ASSERT_TRUE(godette) << godette.error().message;
  ASSERT_TRUE(godette->avatar.isVrm());
  const JointMap map = autoMap(test::humanoid(Convention::Cmu), *godette);
  EXPECT_EQ(targetOf(map, "hips"), "pelvis_Armature");
  EXPECT_EQ(targetOf(map, "leftUpperArm"), "upper_arm.l_Armature");
  EXPECT_EQ(targetOf(map, "rightLowerLeg"), "shin.r_Armature");
  int limbs = 0;
  for (const auto& e : map.entries) limbs += isLimbBone(e.bone);
  EXPECT_EQ(limbs, 8);
  // The avatar's own map is certain; the entries take the lower of both sides' confidences.
  const HumanoidMatch h = matchHumanoid(*godette);
  for (size_t i = 0; i < humanoidBones().size(); ++i) {
    if (std::string(humanoidBones()[i].name) != "upperChest") {
      EXPECT_GE(h.node[i], 0) << humanoidBones()[i].name;
    }
    if (h.node[i] >= 0) {
      EXPECT_EQ(h.confidence[i], 1.0f);
    }
  }
}

struct TempDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("skinlab_jointmap_" + std::to_string(getpid()));
  TempDir() { std::filesystem::create_directories(path); }
  ~TempDir() { std::filesystem::remove_all(path); }
};

TEST(JointMapFile, RoundTrip) {
  const Model src = test::humanoid(Convention::Cmu), dst = test::humanoid(Convention::Blender);
  const JointMap map = autoMap(src, dst);
  TempDir dir;
  const std::string path = (dir.path / "map.json").string();
  ASSERT_TRUE(writeJointMap(map, path));
  auto back = readJointMap(path);
  ASSERT_TRUE(back) << back.error().message;
  ASSERT_EQ(back->entries.size(), map.entries.size());
  for (size_t i = 0; i < map.entries.size(); ++i) {
    EXPECT_EQ(back->entries[i].bone, map.entries[i].bone);
    EXPECT_EQ(back->entries[i].source, map.entries[i].source);
    EXPECT_EQ(back->entries[i].target, map.entries[i].target);
    EXPECT_NEAR(back->entries[i].confidence, map.entries[i].confidence, 1e-3);
  }
}

TEST(JointMapFile, PartialOverrides) {
  const Model src = test::humanoid(Convention::Cmu), dst = test::humanoid(Convention::Blender);
  const JointMap automatic = autoMap(src, dst);
  auto file = parseJointMap(R"({"joints": [{"bone": "leftHand", "target": "hand.R"},
                                            {"bone": "rightHand", "target": ""}],
                                "pairs": {"LHipJoint": "pelvis"}})",
                            "over.json");
  ASSERT_TRUE(file) << file.error().message;
  const JointMap m = overrideJointMap(automatic, *file);
  EXPECT_EQ(targetOf(m, "leftHand"), "hand.R");
  EXPECT_EQ(targetOf(m, "rightHand"), "");  // unmapped
  EXPECT_EQ(targetOf(m, "hips"), "");       // pelvis is now driven by LHipJoint
  bool pair = false;
  for (const auto& e : m.entries) pair |= e.source == "LHipJoint" && e.target == "pelvis" && e.bone.empty();
  EXPECT_TRUE(pair);
  EXPECT_EQ(targetOf(m, "leftUpperArm"), "upper_arm.L");  // untouched
  EXPECT_EQ(m.entries.size(), automatic.entries.size() - 1);
  EXPECT_TRUE(validateJointMap(m, src, dst, "over.json"));
  // Plain pairs at the top level.
  auto plain = parseJointMap(R"({"LeftHip": "thigh.L", "LeftKnee": "shin.L"})", "plain.json");
  ASSERT_TRUE(plain) << plain.error().message;
  EXPECT_EQ(plain->entries.size(), 2u);
}

TEST(JointMapFile, ErrorsNameTheFileAndEntry) {
  auto expectError = [](const std::string& text, const std::string& part) {
    auto r = parseJointMap(text, "bad.json");
    ASSERT_FALSE(r) << text;
    EXPECT_NE(r.error().message.find("bad.json"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(part), std::string::npos) << r.error().message;
  };
  expectError("{ not json", "not valid JSON");
  expectError("[1, 2]", "JSON object");
  expectError(R"({"joints": {}})", "\"joints\" must be an array");
  expectError(R"({"joints": [{"bone": "leftHand"}]})", "joints[0]: no \"target\"");
  expectError(R"({"joints": [{"target": "x"}]})", "joints[0]: needs a \"bone\" or a \"source\"");
  expectError(R"({"joints": [{}, {"bone": "leftWing", "target": "x"}]})", "joints[0]");
  expectError(R"({"joints": [{"bone": "leftWing", "source": "a", "target": "x"}]})", "'leftWing' is not a humanoid bone");
  expectError(R"({"joints": [{"source": 3, "target": "x"}]})", "joints[0].source: expected a string");
  expectError(R"({"Hips": 3})", "\"Hips\": the target must be a joint name");
  expectError(R"({"pairs": []})", "\"pairs\" must be an object");
  auto missing = readJointMap("/nonexistent/dir/map.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/nonexistent/dir/map.json"), std::string::npos);

  const Model src = test::humanoid(Convention::Cmu), dst = test::humanoid(Convention::Blender);
  JointMap m;
  m.entries.push_back({"", "NoSuchJoint", "thigh.L", 1});
  m.entries.push_back({"", "LeftHip", "nope.L", 1});
  m.entries.push_back({"", "LeftKnee", "nope2", 1});
  m.entries.push_back({"", "LeftAnkle", "thigh.L", 1});
  Status s = validateJointMap(m, src, dst, "m.json");
  ASSERT_FALSE(s);
  for (const char* part : {"m.json", "'NoSuchJoint'", "'nope.L', 'nope2'", "'thigh.L' is driven by more than one"})
    EXPECT_NE(s.error().message.find(part), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace skin
