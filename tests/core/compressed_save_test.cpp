// A compressed source (Draco, meshopt) is saved uncompressed: the saved file loads without any
// compression extension and holds exactly the data the decoders gave, and saving it again does
// not grow it.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "core/gltf/import.h"
#include "core/gltf/save_edited.h"
#include "test_paths.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

fs::path scratch() {
  fs::path d = fs::temp_directory_path() / ("skinlab-compressed-save-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

Model load(const std::string& path) {
  Warnings w;
  auto m = importGltf(path, w);
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? std::move(*m) : Model{};
}

bool declares(const Model& m, const std::string& ext) {
  return std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), ext) != m.extensionsUsed.end();
}

// A vertex's non-zero influences as sorted (joint, weight) pairs.
std::vector<std::pair<uint16_t, float>> influencesOf(const Primitive& p, size_t v) {
  std::vector<std::pair<uint16_t, float>> out;
  for (int k = 0; k < p.influences; ++k)
    if (p.weights[v * p.influences + k] != 0.0f) out.push_back({p.joints[v * p.influences + k], p.weights[v * p.influences + k]});
  std::sort(out.begin(), out.end());
  return out;
}

void expectSameData(const Model& a, const Model& b) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
    for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
      const Primitive &x = a.meshes[m].primitives[p], &y = b.meshes[m].primitives[p];
      SCOPED_TRACE("meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]");
      EXPECT_EQ(x.positions, y.positions);
      EXPECT_EQ(x.normals, y.normals);
      EXPECT_EQ(x.texcoords, y.texcoords);
      EXPECT_EQ(x.indices, y.indices);
      // A save writes each vertex's influences largest first: compare them as sets.
      ASSERT_EQ(x.vertexCount(), y.vertexCount());
      size_t differ = 0;
      for (size_t v = 0; v < x.vertexCount(); ++v) differ += influencesOf(x, v) != influencesOf(y, v);
      EXPECT_EQ(differ, 0u);
    }
  }
  EXPECT_EQ(a.animations.size(), b.animations.size());
  EXPECT_EQ(a.skins.size(), b.skins.size());
}

struct Case {
  std::string source, saved;  // saved: a file name in the scratch folder (.glb or .gltf)
  std::string extension;
};

class CompressedSave : public ::testing::TestWithParam<Case> {};

TEST_P(CompressedSave, SavesUncompressedWithTheDecodedData) {
  const Case c = GetParam();
  Model loaded = load(c.source);
  ASSERT_FALSE(loaded.decodedCompression.empty());
  const fs::path out = scratch() / c.saved;
  ASSERT_TRUE(saveEdited(c.source, loaded, out.string()).ok());
  Model saved = load(out.string());
  EXPECT_TRUE(saved.decodedCompression.empty());
  EXPECT_FALSE(declares(saved, c.extension));
  expectSameData(loaded, saved);
  // The saved file as the next source: a second save is the same size.
  const auto first = fs::file_size(out);
  const fs::path again = scratch() / ("again_" + c.saved);
  ASSERT_TRUE(saveEdited(out.string(), saved, again.string()).ok());
  EXPECT_EQ(fs::file_size(again), first);
  expectSameData(saved, load(again.string()));
  std::printf("[ saved ] %s: %zu bytes compressed, %zu saved uncompressed\n", fs::path(c.source).filename().c_str(),
              static_cast<size_t>(fs::file_size(c.source)), static_cast<size_t>(first));
}

std::string fixture(const char* name) { return std::string(SKINLAB_FIXTURES_DIR) + "/compressed/" + name; }

INSTANTIATE_TEST_SUITE_P(
    Files, CompressedSave,
    ::testing::Values(Case{fixture("candy_meshopt.glb"), "meshopt.glb", "EXT_meshopt_compression"},
                      Case{fixture("candy_meshopt_float.glb"), "meshopt_float.gltf", "EXT_meshopt_compression"},
                      Case{fixture("candy_draco.glb"), "draco.glb", "KHR_draco_mesh_compression"},
                      Case{test::realWorldDir() + "/BrainStemDraco/BrainStem.gltf", "brainstem.glb",
                           "KHR_draco_mesh_compression"}),
    [](const auto& info) { return std::to_string(info.index) + "_" + info.param.saved.substr(0, info.param.saved.find('.')); });

}  // namespace
}  // namespace skin
