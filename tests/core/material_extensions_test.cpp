// The material and texture extensions the importer reads: KHR_texture_transform,
// KHR_materials_emissive_strength, KHR_materials_unlit, EXT_texture_webp; unknown extensions
// warn once per extension.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "core/gltf/import.h"
#include "test_paths.h"

namespace skin {
namespace {

// One triangle with a material and two textures; `material` and `texture` are spliced in.
std::vector<unsigned char> document(const std::string& material, const std::string& texture,
                                    const std::string& extensions) {
  // 3 positions (36 bytes) + 3 texcoords (24 bytes), base64 of zeros but the first corner.
  const std::string json = R"({"asset":{"version":"2.0"},)" + extensions + R"(
    "scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0,"TEXCOORD_0":1},"material":0}]}],
    "materials":[)" + material + R"(],
    "textures":[)" + texture + R"(],
    "images":[{"uri":"a.png"},{"uri":"b.webp","mimeType":"image/webp"}],
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
                 {"bufferView":1,"componentType":5126,"count":3,"type":"VEC2"}],
    "bufferViews":[{"buffer":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":24}],
    "buffers":[{"byteLength":60,"uri":"t.bin"}]})";
  return std::vector<unsigned char>(json.begin(), json.end());
}

MemoryFiles files() {
  std::vector<unsigned char> bin(60, 0);
  const float p[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::memcpy(bin.data(), p, sizeof(p));
  return {{"t.bin", bin}, {"a.png", {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}}, {"b.webp", {'R', 'I', 'F', 'F', 0, 0, 0, 0, 'W', 'E', 'B', 'P'}}};
}

Model import(const std::vector<unsigned char>& doc, Warnings& w) {
  auto m = importGltfFromMemory("m.gltf", doc, files(), w);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? std::move(*m) : Model{};
}

TEST(MaterialExtensions, TextureTransformOffsetRotationScaleAndTexCoord) {
  Warnings w;
  Model m = import(document(R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0,"extensions":{"KHR_texture_transform":
                                 {"offset":[0.5,0.25],"rotation":1.5707963,"scale":[2,3],"texCoord":0}}}}})",
                            R"({"source":0})", R"("extensionsUsed":["KHR_texture_transform"],)"),
                   w);
  ASSERT_EQ(m.materials.size(), 1u);
  const glm::mat3& t = m.materials[0].baseColorUv;
  // uv (1, 0): scaled to (2, 0), turned a quarter to (0, 2), offset to (0.5, 2.25).
  const glm::vec3 a = t * glm::vec3(1, 0, 1);
  EXPECT_NEAR(a.x, 0.5f, 1e-5f);
  EXPECT_NEAR(a.y, 2.25f, 1e-5f);
  // uv (0, 1): scaled to (0, 3), turned to (-3, 0), offset to (-2.5, 0.25).
  const glm::vec3 b = t * glm::vec3(0, 1, 1);
  EXPECT_NEAR(b.x, -2.5f, 1e-5f);
  EXPECT_NEAR(b.y, 0.25f, 1e-5f);
  for (const auto& item : w.items) EXPECT_EQ(item.find("KHR_texture_transform"), std::string::npos) << item;
}

TEST(MaterialExtensions, EmissiveStrengthAndUnlit) {
  Warnings w;
  Model m = import(document(R"({"emissiveFactor":[1,0.5,0],"extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":4},
                                 "KHR_materials_unlit":{}}})",
                            R"({"source":0})",
                            R"("extensionsUsed":["KHR_materials_emissive_strength","KHR_materials_unlit"],)"),
                   w);
  ASSERT_EQ(m.materials.size(), 1u);
  EXPECT_EQ(m.materials[0].emissive, glm::vec3(4, 2, 0));
  EXPECT_TRUE(m.materials[0].unlit);
}

TEST(MaterialExtensions, WebpSourceWinsOverTheFallback) {
  Warnings w;
  Model m = import(document(R"({"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}})",
                            R"({"source":0,"extensions":{"EXT_texture_webp":{"source":1}}})",
                            R"("extensionsUsed":["EXT_texture_webp"],)"),
                   w);
  ASSERT_EQ(m.textures.size(), 1u);
  EXPECT_EQ(m.textures[0].image, 1);
  for (const auto& item : w.items) EXPECT_EQ(item.find("webp"), std::string::npos) << item;
}

TEST(MaterialExtensions, UnknownExtensionsWarnOncePerExtensionNotPerObject) {
  Warnings w;
  Model m = import(document(R"({"extensions":{"KHR_materials_sheen":{}}})",
                            R"({"source":0,"extensions":{"KHR_texture_basisu":{"source":0}}})",
                            R"("extensionsUsed":["KHR_materials_sheen","KHR_texture_basisu"],)"),
                   w);
  size_t sheen = 0, basisu = 0;
  for (const auto& item : w.items) {
    sheen += item.find("KHR_materials_sheen") != std::string::npos;
    basisu += item.find("KHR_texture_basisu") != std::string::npos;
  }
  EXPECT_EQ(sheen, 1u);
  EXPECT_EQ(basisu, 1u);
}

TEST(MaterialExtensions, GodettesTextureTransformIsRead) {
  Warnings w;
  auto m = importGltf(test::realWorldDir() + "/Godette/Godette_vrm_v4.vrm", w);
  ASSERT_TRUE(m.ok()) << m.error().message;
  size_t transformed = 0, unlit = 0;
  for (const auto& mat : m->materials) {
    transformed += mat.baseColorUv != glm::mat3(1.0f);
    unlit += mat.unlit;
  }
  // Face and Body carry KHR_texture_transform with scale 1 and offset 0 (identity), and three
  // of the four materials are unlit.
  EXPECT_EQ(transformed, 0u);
  EXPECT_EQ(unlit, 3u);
  std::printf("[ Godette ] %zu materials: %zu with a texture transform, %zu unlit\n", m->materials.size(), transformed, unlit);
}

}  // namespace
}  // namespace skin
