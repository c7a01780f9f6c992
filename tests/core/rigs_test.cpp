// The rigs the project ships: the committed files are exactly what the generator writes, they
// load as valid glTF, and the eight-influence rig really uses JOINTS_1.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/anim/sample.h"
#include "core/gltf/export.h"
#include "core/gltf/import.h"
#include "core/model_info.h"
#include "core/rig/generate.h"
#include "core/skinning/skin_model.h"
#include "test_paths.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

std::vector<char> bytesOf(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(Rigs, CommittedAssetsMatchTheGenerator) {
  fs::path dir = fs::temp_directory_path() / ("skinlab-rigs-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (auto& [name, model] : {std::pair{"candy_wrapper.glb", makeCandyWrapperRig()},
                              std::pair{"eight_influences.glb", makeEightInfluenceRig()},
                              std::pair{"gloved_arm.glb", makeGlovedArmRig()}}) {
    ASSERT_TRUE(exportGltf(model, (dir / name).string()).ok());
    EXPECT_EQ(bytesOf(dir / name), bytesOf(fs::path(test::projectAssets()) / name))
        << name << " differs from what `skinlab make-rigs` writes: run it and commit assets/";
  }
  fs::remove_all(dir);
}

TEST(Rigs, LoadWithoutWarnings) {
  for (const char* name : {"candy_wrapper.glb", "eight_influences.glb", "gloved_arm.glb"}) {
    Warnings w;
    auto m = importGltf(test::projectAssets() + "/" + name, w);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_TRUE(w.empty()) << w.items[0];
  }
}

TEST(Rigs, CandyWrapperHasTheDocumentedAnimations) {
  Warnings w;
  auto m = importGltf(test::projectAssets() + "/candy_wrapper.glb", w);
  ASSERT_TRUE(m.ok());
  ASSERT_EQ(m->animations.size(), 2u);
  EXPECT_EQ(m->animations[0].name, "twist");
  EXPECT_EQ(m->animations[1].name, "bend");
  for (auto [index, degrees, axis] : {std::tuple{0, 180.0f, glm::vec3(1, 0, 0)}, std::tuple{1, 150.0f, glm::vec3(0, 0, 1)}}) {
    Pose p = restPose(*m);
    applyAnimation(*m, m->animations[index], CandyWrapperShape::kDuration, p);
    glm::quat q = p.local[1].rotation;
    EXPECT_NEAR(glm::degrees(glm::angle(q)), degrees, 1e-3f);
    EXPECT_GT(std::abs(glm::dot(glm::axis(q), axis)), 0.9999f);
  }
}

TEST(Rigs, EightInfluencesSkinsWithAllEight) {
  Warnings w;
  auto m = importGltf(test::projectAssets() + "/eight_influences.glb", w);
  ASSERT_TRUE(m.ok());
  const Primitive& prim = m->meshes[0].primitives[0];
  EXPECT_EQ(prim.influences, 8);
  EXPECT_EQ(maxInfluencesUsed(prim), 8);
  // Posed, each vertex must be the weighted sum over all 8 joint matrices.
  Pose pose = restPose(*m);
  applyAnimation(*m, m->animations[0], 0.7f, pose);
  auto draws = skinnedDraws(*m);
  auto out = deformDraws(*m, draws, pose, {Method::Lbs, Kernel::Reference, 1});
  auto palette = jointMatrices(*m, 0, worldTransforms(*m, pose));
  double fromLast4 = 0;
  for (size_t v = 0; v < prim.vertexCount(); v += 97) {
    glm::mat4 all(0.0f);
    for (int k = 0; k < 8; ++k) all += prim.weights[v * 8 + k] * palette[prim.joints[v * 8 + k]];
    glm::vec3 want = glm::vec3(all * glm::vec4(prim.positions[v], 1));
    EXPECT_LT(glm::length(out[0].positions[v] - want), 1e-5f);
    for (int k = 4; k < 8; ++k) fromLast4 += prim.weights[v * 8 + k];
  }
  EXPECT_GT(fromLast4, 1.0);  // JOINTS_1 carries real weight, not zeros
}

}  // namespace
}  // namespace skin
