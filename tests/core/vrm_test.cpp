// VRM avatars: the humanoid bone map of both versions, what is wrong in it (warned, never
// fatal), what is not simulated, and which way the avatar faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/gltf/file_types.h"
#include "core/gltf/import.h"
#include "core/gltf/vrm.h"
#include "core/model_info.h"
#include "core/rig/facing.h"
#include "test_paths.h"

namespace skin {
namespace {

const std::string kGodette = test::sharedDir() + "/real-world/Godette/Godette_vrm_v4.vrm";

// A .gltf with no meshes: `nodes` and `extensions` are JSON text spliced in.
Result<Model> importJson(const std::string& nodes, const std::string& extensions, Warnings& w,
                         const std::string& used = "") {
  std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" + nodes + "]";
  if (!used.empty()) json += R"(,"extensionsUsed":[)" + used + "]";
  if (!extensions.empty()) json += R"(,"extensions":{)" + extensions + "}";
  json += "}";
  return importGltfFromMemory("avatar.gltf", std::vector<unsigned char>(json.begin(), json.end()), {}, w);
}

bool hasWarning(const Warnings& w, const std::string& part) {
  return std::any_of(w.items.begin(), w.items.end(), [&](const std::string& s) { return s.find(part) != std::string::npos; });
}

std::string all(const Warnings& w) {
  std::string s;
  for (const auto& x : w.items) s += x + "\n";
  return s;
}

// hips (0) with two upper legs: 1 at x = legX, 2 at -legX; 3 is a spare node.
const char* kLegs = R"({"name":"hips","translation":[0,1,0],"children":[1,2,3]},
  {"name":"legL","translation":[LEFT,-0.1,0]},{"name":"legR","translation":[RIGHT,-0.1,0]},{"name":"spare"})";
std::string legs(float x) {
  std::string s = kLegs;
  s.replace(s.find("LEFT"), 4, std::to_string(x));
  s.replace(s.find("RIGHT"), 5, std::to_string(-x));
  return s;
}

TEST(Vrm, GodetteHumanoidMapNamesTheRightNodes) {
  if (!std::filesystem::exists(kGodette)) GTEST_SKIP() << kGodette << " is missing";
  Warnings w;
  auto m = importGltf(kGodette, w);
  ASSERT_TRUE(m) << m.error().message;
  const Avatar& a = m->avatar;
  EXPECT_EQ(a.version, VrmVersion::V0);
  EXPECT_EQ(a.specVersion, "0.0");
  EXPECT_EQ(a.humanBones.size(), 45u);
  EXPECT_EQ(a.title, "Low-Poly Godette");
  EXPECT_EQ(a.author, "SirRichard94");
  EXPECT_EQ(a.licence, "CC_BY");
  auto nodeName = [&](const char* bone) {
    const int n = a.nodeOf(bone);
    return n < 0 ? std::string("none") : m->nodes[n].name;
  };
  EXPECT_EQ(nodeName("hips"), "pelvis_Armature");
  EXPECT_EQ(nodeName("spine"), "tummy_Armature");
  EXPECT_EQ(nodeName("chest"), "chest_Armature");
  EXPECT_EQ(nodeName("neck"), "neck_Armature");
  EXPECT_EQ(nodeName("head"), "head_Armature");
  EXPECT_EQ(nodeName("leftUpperArm"), "upper_arm.l_Armature");
  EXPECT_EQ(nodeName("rightUpperArm"), "upper_arm.r_Armature");
  EXPECT_EQ(nodeName("leftUpperLeg"), "thigh.l_Armature");
  EXPECT_EQ(nodeName("rightFoot"), "foot.r_Armature");
  // VRM 0.x thumbs in VRM 1.0's names: 0.x Proximal is 1.0 Metacarpal, Intermediate is Proximal.
  EXPECT_EQ(nodeName("leftThumbMetacarpal"), "thumb.1.l_Armature");
  EXPECT_EQ(nodeName("leftThumbProximal"), "thumb.2.l_Armature");
  EXPECT_EQ(nodeName("leftThumbDistal"), "thumb.3.l_Armature");
  EXPECT_EQ(nodeName("leftThumbIntermediate"), "none");
  EXPECT_EQ(a.humanBones.front().name, "hips");  // the specification's order
  const std::string* bone = a.boneOf(a.nodeOf("leftHand"));
  ASSERT_NE(bone, nullptr);
  EXPECT_EQ(*bone, "leftHand");
  // Spring bones: 3 groups, 8 chain roots; counted and reported as not simulated.
  EXPECT_EQ(a.springChains, 8);
  EXPECT_GE(a.springJoints, 8);
  EXPECT_EQ(a.colliders, 4);
  ASSERT_EQ(a.notSimulated.size(), 1u);
  EXPECT_NE(a.notSimulated[0].find("spring bone chains are not simulated"), std::string::npos);
  EXPECT_TRUE(hasWarning(w, "Godette_vrm_v4.vrm: extensions.VRM.secondaryAnimation: 3 spring bone groups with 8 chains"))
      << all(w);
  EXPECT_TRUE(hasWarning(w, "2 MToon materials are drawn with their glTF base colour")) << all(w);
  // Nothing wrong with its bone map.
  EXPECT_FALSE(hasWarning(w, "humanBones")) << all(w);
  // It faces -Z, as VRM 0.x says, and its legs agree.
  const Facing f = facingOf(facingInputOf(*m));
  EXPECT_EQ(f.source, FacingSource::HumanoidBones);
  EXPECT_NEAR(f.front.z, -1.0f, 1e-3f);
  EXPECT_NEAR(std::abs(frontYawDegrees(f.front)), 180.0f, 0.1f);
  // `skinlab info` says it is an avatar.
  EXPECT_NE(describeModel(*m, w).find("avatar: VRM 0.x 'Low-Poly Godette' by SirRichard94, licence CC_BY, 45 humanoid bones"),
            std::string::npos);
}

TEST(Vrm, Version0BadIndicesDuplicatesAndUnknownNamesAreWarnedNotFatal) {
  Warnings w;
  auto m = importJson(legs(-0.1f), R"("VRM":{"specVersion":"0.0","humanoid":{"humanBones":[
      {"bone":"hips","node":0},
      {"bone":"leftUpperLeg","node":1},
      {"bone":"rightUpperLeg","node":99},
      {"bone":"leftUpperLeg","node":3},
      {"bone":"tail","node":3},
      {"bone":"spine","node":1},
      {"bone":"leftThumbMetacarpal","node":3},
      {"bone":"chest","node":-2},
      {"node":3}
    ]},"secondaryAnimation":{"boneGroups":[{"bones":[3,42]}],"colliderGroups":[{"node":0,"colliders":[{"radius":0.1},{"radius":0.2}]}]}})",
                      w, R"("VRM")");
  ASSERT_TRUE(m) << m.error().message;
  const Avatar& a = m->avatar;
  EXPECT_EQ(a.version, VrmVersion::V0);
  ASSERT_EQ(a.humanBones.size(), 2u) << all(w);
  EXPECT_EQ(a.nodeOf("hips"), 0);
  EXPECT_EQ(a.nodeOf("leftUpperLeg"), 1);
  EXPECT_EQ(a.nodeOf("rightUpperLeg"), -1);
  EXPECT_TRUE(hasWarning(w, "avatar.gltf: extensions.VRM.humanoid.humanBones[2].node: node 99 does not exist (the file has 4 nodes)"))
      << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRM.humanoid.humanBones[3]: leftUpperLeg is mapped a second time "
                            "(extensions.VRM.humanoid.humanBones[1] is kept)"))
      << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRM.humanoid.humanBones[4].bone: \"tail\" is not a VRM 0.x humanoid bone")) << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRM.humanoid.humanBones[5]: node 1 is already leftUpperLeg")) << all(w);
  EXPECT_TRUE(hasWarning(w, "humanBones[6].bone: \"leftThumbMetacarpal\" is not a VRM 0.x humanoid bone")) << all(w);
  EXPECT_TRUE(hasWarning(w, "humanBones[7].node: is not a node index")) << all(w);
  EXPECT_TRUE(hasWarning(w, "humanBones[8].bone: missing")) << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRM.humanoid: no spine, head, leftLowerLeg")) << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRM.secondaryAnimation.boneGroups[0].bones[1]: node 42 does not exist")) << all(w);
  EXPECT_EQ(a.springChains, 1);
  EXPECT_EQ(a.colliders, 2);
  // No right leg: the front comes from the 0.x convention.
  const Facing f = facingOf(facingInputOf(*m));
  EXPECT_EQ(f.source, FacingSource::Convention);
  EXPECT_EQ(f.front, glm::vec3(0, 0, -1));
}

TEST(Vrm, Version1MapIsAnObjectOfBonesAndItsAvatarFacesPlusZ) {
  Warnings w;
  auto m = importJson(legs(0.1f), R"("VRMC_vrm":{"specVersion":"1.0",
      "meta":{"name":"Test","authors":["A","B"],"licenseUrl":"https://vrm.dev/licenses/1.0/"},
      "humanoid":{"humanBones":{"hips":{"node":0},"leftUpperLeg":{"node":1},"rightUpperLeg":{"node":2},
                                "leftThumbIntermediate":{"node":3},"head":{"node":7},"spine":{"node":"1"},"chest":{"name":"no node"}}}},
    "VRMC_springBone":{"specVersion":"1.0","colliders":[{"node":0},{"node":5}],
                       "springs":[{"joints":[{"node":3},{"node":2}]},{"joints":[{"node":3}]}]})",
                      w, R"("VRMC_vrm","VRMC_springBone")");
  ASSERT_TRUE(m) << m.error().message;
  const Avatar& a = m->avatar;
  EXPECT_EQ(a.version, VrmVersion::V1);
  EXPECT_EQ(a.title, "Test");
  EXPECT_EQ(a.author, "A, B");
  EXPECT_EQ(a.licence, "https://vrm.dev/licenses/1.0/");
  ASSERT_EQ(a.humanBones.size(), 3u) << all(w);
  EXPECT_EQ(a.humanBones[1].name, "leftUpperLeg");
  EXPECT_TRUE(hasWarning(w, "extensions.VRMC_vrm.humanoid.humanBones.leftThumbIntermediate: \"leftThumbIntermediate\" is "
                            "not a VRM 1.0 humanoid bone"))
      << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRMC_vrm.humanoid.humanBones.head.node: node 7 does not exist")) << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRMC_vrm.humanoid.humanBones.spine.node: is not a node index")) << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRMC_vrm.humanoid.humanBones.chest.node: missing")) << all(w);
  EXPECT_TRUE(hasWarning(w, "extensions.VRMC_springBone.colliders[1].node: node 5 does not exist")) << all(w);
  EXPECT_EQ(a.springChains, 2);
  EXPECT_EQ(a.springJoints, 2);
  EXPECT_EQ(a.colliders, 2);
  EXPECT_TRUE(hasWarning(w, "extensions.VRMC_springBone: 2 springs (2 joints) and 2 colliders: spring bone chains are not simulated"))
      << all(w);
  const Facing f = facingOf(facingInputOf(*m));
  EXPECT_EQ(f.source, FacingSource::HumanoidBones);
  EXPECT_NEAR(f.front.z, 1.0f, 1e-6f);
  EXPECT_NEAR(frontYawDegrees(f.front), 0.0f, 1e-4f);
}

TEST(Vrm, NodeConstraintsAreCountedAndListed) {
  Warnings w;
  auto m = importJson(R"({"children":[1,2,3]},
      {"extensions":{"VRMC_node_constraint":{"constraint":{"aim":{"source":0,"aimAxis":"PositiveY"}}}}},
      {"extensions":{"VRMC_node_constraint":{"constraint":{"roll":{"source":9,"rollAxis":"X"}}}}},
      {"extensions":{"VRMC_node_constraint":{"specVersion":"1.0"}}})",
                      R"("VRMC_vrm":{"specVersion":"1.0","humanoid":{"humanBones":{"hips":{"node":0}}}})", w);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->avatar.constraints, 2);
  EXPECT_TRUE(hasWarning(w, "nodes[2].extensions.VRMC_node_constraint.constraint.roll.source: node 9 does not exist")) << all(w);
  EXPECT_TRUE(hasWarning(w, "nodes[3].extensions.VRMC_node_constraint.constraint: no roll, aim or rotation constraint")) << all(w);
  EXPECT_TRUE(hasWarning(w, "VRMC_node_constraint: 2 node constraints (1 aim, 1 roll; nodes[1], nodes[2]) are not simulated"))
      << all(w);
  // Without legs or arms a 1.0 avatar faces +Z by convention.
  const Facing f = facingOf(facingInputOf(*m));
  EXPECT_EQ(f.source, FacingSource::Convention);
  EXPECT_EQ(f.front, glm::vec3(0, 0, 1));
}

TEST(Vrm, ExtensionsOfTheWrongShapeAreIgnoredWithAWarning) {
  Warnings w;
  auto m = importJson(R"({})", R"("VRM":[1,2],"VRMC_springBone":{"springs":7})", w);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_FALSE(m->avatar.isVrm());  // tinygltf drops an extension that is no object
  Warnings w2;
  auto m2 = importJson(R"({})", R"("VRM":{"humanoid":{"humanBones":{"hips":0}}})", w2);
  ASSERT_TRUE(m2) << m2.error().message;
  EXPECT_TRUE(m2->avatar.isVrm());
  EXPECT_TRUE(m2->avatar.humanBones.empty());
  EXPECT_TRUE(hasWarning(w2, "extensions.VRM.humanoid.humanBones: missing or not an array")) << all(w2);
}

TEST(Vrm, AModelThatIsNoAvatarFacesPlusZ) {
  Warnings w;
  auto m = importJson(legs(-0.1f), "", w);
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_FALSE(m->avatar.isVrm());
  EXPECT_EQ(facingOf(facingInputOf(*m)).front, glm::vec3(0, 0, 1));
}

TEST(Facing, BonesGiveTheFrontAboutAnyUpAxis) {
  FacingInput in;
  in.vrm = VrmVersion::V0;
  in.left = glm::vec3(1, 0, 0);
  in.right = glm::vec3(-1, 0, 0);
  EXPECT_EQ(facingOf(in).front, glm::vec3(0, 0, 1));  // the bones win over the convention
  in.up = glm::vec3(0, 0, 1);                         // Z up: the front is -Y
  EXPECT_EQ(facingOf(in).front, glm::vec3(0, -1, 0));
  in.up = glm::vec3(0, 1, 0);
  in.left = in.right = glm::vec3(0, 1, 0);  // one point: no direction, the 0.x convention
  EXPECT_EQ(facingOf(in).source, FacingSource::Convention);
  EXPECT_EQ(facingOf(in).front, glm::vec3(0, 0, -1));
  in.left = glm::vec3(0, 2, 0);  // one above the other: no direction either
  EXPECT_EQ(facingOf(in).source, FacingSource::Convention);
  in.left = glm::vec3(NAN, 0, 0);
  EXPECT_EQ(facingOf(in).source, FacingSource::Convention);
  EXPECT_NEAR(frontYawDegrees(glm::vec3(1, 0, 0)), 90.0f, 1e-4f);
}

TEST(ModelFileTypes, OneTableOfExtensions) {
  EXPECT_EQ(modelFileExtensions(), (std::vector<std::string>{".glb", ".gltf", ".vrm"}));
  ASSERT_NE(modelFileTypeOf("a/Godette.VRM"), nullptr);
  EXPECT_TRUE(modelFileTypeOf("x.vrm")->binary);
  EXPECT_EQ(modelFileTypeOf("x.json"), nullptr);
  EXPECT_EQ(modelFileTypeOf("vrm"), nullptr);
  EXPECT_EQ(modelFileList(), ".glb, .gltf or .vrm");
  const auto& ext = gltf::vrmExtensions();
  for (const char* e : {"VRM", "VRMC_vrm", "VRMC_springBone", "VRMC_node_constraint", "VRMC_materials_mtoon"})
    EXPECT_NE(std::find(ext.begin(), ext.end(), e), ext.end()) << e;
  EXPECT_EQ(gltf::vrmHumanBoneNames().size(), 55u);
}

}  // namespace
}  // namespace skin
