// Compact saves: compaction over hand-made documents (every kind of reference renumbered,
// alignment kept, unknown extensions keep everything), then real models painted and saved ten
// times over themselves (save, reload, paint, save) without the file growing, every reload the
// same as what was saved; and the source as loaded (SourceFile): a changed, touched or deleted
// source is told apart, and a save never mixes what is on disk now into the loaded model.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/gltf/compact.h"
#include "core/gltf/save_edited.h"
#include "core/gltf/source_file.h"
#include "core/paint/brush.h"
#include "core/paint/mesh_ops.h"

namespace skin {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using Bytes = std::vector<unsigned char>;

fs::path scratch(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("skinlab-compact-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string shared(const std::string& rel) { return (fs::path(SKINLAB_SHARED_DIR) / rel).string(); }

Bytes range(size_t n, unsigned char first) {
  Bytes b(n);
  for (size_t i = 0; i < n; ++i) b[i] = static_cast<unsigned char>(first + i);
  return b;
}

// ---- compactDocument on hand-made documents

// Buffer 0 (movable, 64 bytes), buffer 1 (an external file, kept in place), buffer 2 (unused).
// Views: 0 unused, 1 positions, 2 indices (odd offset), 3 an image, 4 sparse indices, 5 unused in
// buffer 1, 6 in buffer 1 (animation input), 7 Draco data.
Json handMade() {
  return Json::parse(R"({
    "asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_draco_mesh_compression", "KHR_materials_unlit"],
    "buffers": [{"byteLength": 64}, {"byteLength": 40, "uri": "a.bin"}, {"byteLength": 8}],
    "bufferViews": [
      {"buffer": 0, "byteOffset": 0, "byteLength": 8},
      {"buffer": 0, "byteOffset": 8, "byteLength": 12},
      {"buffer": 0, "byteOffset": 21, "byteLength": 3},
      {"buffer": 0, "byteOffset": 24, "byteLength": 10},
      {"buffer": 0, "byteOffset": 36, "byteLength": 4},
      {"buffer": 1, "byteOffset": 0, "byteLength": 16},
      {"buffer": 1, "byteOffset": 16, "byteLength": 8},
      {"buffer": 0, "byteOffset": 40, "byteLength": 24}
    ],
    "accessors": [
      {"bufferView": 0, "componentType": 5126, "count": 2, "type": "SCALAR"},
      {"bufferView": 1, "componentType": 5126, "count": 1, "type": "VEC3"},
      {"bufferView": 2, "componentType": 5121, "count": 3, "type": "SCALAR"},
      {"componentType": 5126, "count": 1, "type": "VEC3",
       "sparse": {"count": 1, "indices": {"bufferView": 4, "componentType": 5125}, "values": {"bufferView": 1}}},
      {"bufferView": 6, "componentType": 5126, "count": 2, "type": "SCALAR"},
      {"bufferView": 5, "componentType": 5126, "count": 4, "type": "SCALAR"},
      {"componentType": 5126, "count": 1, "type": "VEC3"}
    ],
    "images": [{"bufferView": 3, "mimeType": "image/png"}],
    "materials": [{"extensions": {"KHR_materials_unlit": {}}}],
    "meshes": [{"primitives": [
      {"attributes": {"POSITION": 1}, "indices": 2, "targets": [{"POSITION": 3}]},
      {"attributes": {"POSITION": 6}, "extensions": {"KHR_draco_mesh_compression": {"bufferView": 7, "attributes": {"POSITION": 0}}}}
    ]}],
    "animations": [{"samplers": [{"input": 4, "output": 3}], "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}],
    "nodes": [{"mesh": 0}]
  })");
}

TEST(Compact, DropsWhatNothingNamesAndRenumbersEveryReference) {
  Json doc = handMade();
  std::vector<CompactBuffer> buffers = {{range(64, 0), true}, {{}, false}, {range(8, 100), true}};
  auto r = compactDocument(doc, buffers);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_TRUE(r->keptAllBecause.empty());
  EXPECT_EQ(r->accessorsDropped, 2u);  // 0 and 5
  EXPECT_EQ(r->viewsDropped, 2u);      // 0 and 5
  EXPECT_EQ(r->buffersDropped, 1u);    // 2
  ASSERT_EQ(buffers.size(), 2u);
  ASSERT_EQ(doc["buffers"].size(), 2u);
  EXPECT_EQ(doc["buffers"][1]["uri"], "a.bin");
  EXPECT_EQ(doc["buffers"][1]["byteLength"], 40);  // untouched: the file stays as it is
  // Accessors 1,2,3,4,6 -> 0..4; views 1,2,3,4,6,7 -> 0..5.
  const Json& prim = doc["meshes"][0]["primitives"][0];
  EXPECT_EQ(prim["attributes"]["POSITION"], 0);
  EXPECT_EQ(prim["indices"], 1);
  EXPECT_EQ(prim["targets"][0]["POSITION"], 2);
  EXPECT_EQ(doc["meshes"][0]["primitives"][1]["attributes"]["POSITION"], 4);
  EXPECT_EQ(doc["meshes"][0]["primitives"][1]["extensions"]["KHR_draco_mesh_compression"]["bufferView"], 5);
  EXPECT_EQ(doc["meshes"][0]["primitives"][1]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"], 0);
  EXPECT_EQ(doc["animations"][0]["samplers"][0]["input"], 3);
  EXPECT_EQ(doc["animations"][0]["samplers"][0]["output"], 2);
  EXPECT_EQ(doc["images"][0]["bufferView"], 2);
  ASSERT_EQ(doc["accessors"].size(), 5u);
  EXPECT_EQ(doc["accessors"][0]["bufferView"], 0);
  EXPECT_EQ(doc["accessors"][2]["sparse"]["indices"]["bufferView"], 3);
  EXPECT_EQ(doc["accessors"][2]["sparse"]["values"]["bufferView"], 0);
  EXPECT_EQ(doc["accessors"][3]["bufferView"], 4);
  ASSERT_EQ(doc["bufferViews"].size(), 6u);
  // The external buffer's view keeps its offset; the movable buffer's views moved down by the
  // 8 dropped bytes, each keeping its offset modulo 4, and hold the same bytes.
  EXPECT_EQ(doc["bufferViews"][4]["buffer"], 1);
  EXPECT_EQ(doc["bufferViews"][4]["byteOffset"], 16);
  const Bytes before = range(64, 0);
  const size_t oldOffsets[] = {8, 21, 24, 36, 40};
  const size_t movedViews[] = {0, 1, 2, 3, 5};
  for (size_t k = 0; k < 5; ++k) {
    const Json& v = doc["bufferViews"][movedViews[k]];
    const size_t at = v["byteOffset"], len = v["byteLength"];
    EXPECT_EQ(at % 4, oldOffsets[k] % 4) << k;
    EXPECT_EQ(v["buffer"], 0);
    ASSERT_LE(at + len, buffers[0].bytes.size());
    EXPECT_TRUE(std::equal(buffers[0].bytes.begin() + at, buffers[0].bytes.begin() + at + len, before.begin() + oldOffsets[k])) << k;
  }
  EXPECT_EQ(buffers[0].bytes.size(), 56u);
  EXPECT_EQ(doc["buffers"][0]["byteLength"], 56);
  EXPECT_EQ(r->bytesBefore, 72u);
  EXPECT_EQ(r->bytesAfter, 56u);
}

TEST(Compact, MeshoptSourceRangesMoveWithTheirBuffer) {
  Json doc = Json::parse(R"({
    "extensionsUsed": ["EXT_meshopt_compression"],
    "buffers": [{"byteLength": 32}, {"byteLength": 16, "extensions": {"EXT_meshopt_compression": {"fallback": true}}}],
    "bufferViews": [
      {"buffer": 0, "byteOffset": 0, "byteLength": 16},
      {"buffer": 1, "byteOffset": 0, "byteLength": 16,
       "extensions": {"EXT_meshopt_compression": {"buffer": 0, "byteOffset": 20, "byteLength": 12, "byteStride": 4, "count": 4, "mode": "ATTRIBUTES"}}}
    ],
    "accessors": [{"bufferView": 1, "componentType": 5126, "count": 4, "type": "SCALAR"}],
    "skins": [{"joints": [0], "inverseBindMatrices": 0}],
    "nodes": [{}]
  })");
  std::vector<CompactBuffer> buffers = {{range(32, 0), true}, {{}, false}};
  auto r = compactDocument(doc, buffers);
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(doc["bufferViews"].size(), 1u);
  EXPECT_EQ(doc["skins"][0]["inverseBindMatrices"], 0);
  const Json& ext = doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"];
  EXPECT_EQ(ext["buffer"], 0);
  EXPECT_EQ(doc["bufferViews"][0]["buffer"], 1);  // the fallback buffer is still named
  const size_t at = ext["byteOffset"];
  EXPECT_EQ(at % 4, 0u);
  ASSERT_EQ(buffers[0].bytes.size(), 12u);
  EXPECT_EQ(buffers[0].bytes[at], 20);
}

TEST(Compact, AnUnknownExtensionKeepsEverything) {
  Json doc = handMade();
  doc["meshes"][0]["primitives"][0]["extensions"] = {{"CESIUM_primitive_outline", {{"indices", 0}}}};
  const Json before = doc;
  std::vector<CompactBuffer> buffers = {{range(64, 0), true}, {{}, false}, {range(8, 100), true}};
  auto r = compactDocument(doc, buffers);
  ASSERT_TRUE(r);
  EXPECT_NE(r->keptAllBecause.find("CESIUM_primitive_outline"), std::string::npos);
  EXPECT_EQ(doc, before);
  EXPECT_EQ(buffers.size(), 3u);
  EXPECT_EQ(buffers[0].bytes, range(64, 0));
}

TEST(Compact, ABadIndexIsAnErrorAndChangesNothing) {
  Json doc = handMade();
  doc["skins"] = Json::array({Json{{"joints", {0}}, {"inverseBindMatrices", 99}}});
  const Json before = doc;
  std::vector<CompactBuffer> buffers = {{range(64, 0), true}, {{}, false}, {range(8, 100), true}};
  auto r = compactDocument(doc, buffers);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("skins[0].inverseBindMatrices: accessor 99 does not exist"), std::string::npos)
      << r.error().message;
  EXPECT_EQ(doc, before);
  EXPECT_EQ(buffers[0].bytes, range(64, 0));

  doc["skins"][0]["inverseBindMatrices"] = 1;
  doc["bufferViews"][3]["byteLength"] = 1000;  // the image's: read whole, never trimmed
  r = compactDocument(doc, buffers);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("bufferViews[3]: bytes 24 to 1024 lie past the end of buffers[0]"), std::string::npos)
      << r.error().message;
}

// ---- real models: paint, save over itself ten times

Model importOf(const std::string& path) {
  auto src = readSourceFile(path);
  EXPECT_TRUE(src) << (src ? "" : src.error().message);
  if (!src) return {};
  Warnings w;
  auto m = importSource(*src, w);
  EXPECT_TRUE(m) << (m ? "" : m.error().message);
  return m ? std::move(*m) : Model{};
}

// Changes some weights of the first skinned primitive: 200 vertices from one that moves with
// the round get more of one joint, as a brush would give them. (Only one primitive: primitives
// that share their vertices in the file, as Godette's do, need one copy of the skin data while
// they are painted alike, and two once they are not.)
void paintRound(Model& m, int round) {
  paint::Rules rules;
  rules.maxInfluences = 4;  // the viewer's default: the file keeps one JOINTS/WEIGHTS set
  for (auto& mesh : m.meshes)
    for (auto& prim : mesh.primitives) {
      if (prim.influences == 0 || prim.vertexCount() == 0) continue;
      const size_t n = prim.vertexCount(), start = n / 11 * static_cast<size_t>(round + 1);
      for (size_t k = 0; k < std::min<size_t>(200, n); ++k) {
        const size_t v = (start + k) % n;
        auto list = paint::read(prim, v);
        const uint16_t j = list.front().joint == kFollowRoot ? 0 : list.front().joint;
        paint::setWeight(list, j, std::min(1.0f, paint::weightOf(list, j) + 0.05f * static_cast<float>(round + 1)), rules);
        paint::write(prim, v, list);
      }
      return;
    }
}

void expectSameModel(const Model& a, const Model& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    ASSERT_EQ(a.meshes[m].primitives.size(), b.meshes[m].primitives.size());
    for (size_t p = 0; p < a.meshes[m].primitives.size(); ++p) {
      const Primitive& x = a.meshes[m].primitives[p];
      const Primitive& y = b.meshes[m].primitives[p];
      ASSERT_EQ(x.positions, y.positions);
      ASSERT_EQ(x.normals, y.normals);
      ASSERT_EQ(x.texcoords, y.texcoords);
      ASSERT_EQ(x.indices, y.indices);
      ASSERT_EQ(x.targets.size(), y.targets.size());
      for (size_t t = 0; t < x.targets.size(); ++t) ASSERT_EQ(x.targets[t].positions, y.targets[t].positions);
      for (size_t v = 0; v < x.vertexCount(); ++v) {
        const auto ix = paint::read(x, v), iy = paint::read(y, v);
        ASSERT_EQ(ix.size(), iy.size()) << "mesh " << m << " primitive " << p << " vertex " << v;
        for (size_t k = 0; k < ix.size(); ++k) {
          ASSERT_EQ(ix[k].joint, iy[k].joint);
          ASSERT_NEAR(ix[k].weight, iy[k].weight, 1e-6f);
        }
      }
    }
  }
  ASSERT_EQ(a.skins.size(), b.skins.size());
  for (size_t s = 0; s < a.skins.size(); ++s) ASSERT_EQ(a.skins[s].inverseBind, b.skins[s].inverseBind);
  ASSERT_EQ(a.animations.size(), b.animations.size());
  for (size_t i = 0; i < a.animations.size(); ++i) {
    ASSERT_EQ(a.animations[i].samplers.size(), b.animations[i].samplers.size());
    for (size_t s = 0; s < a.animations[i].samplers.size(); ++s) {
      ASSERT_EQ(a.animations[i].samplers[s].times, b.animations[i].samplers[s].times);
      ASSERT_EQ(a.animations[i].samplers[s].values, b.animations[i].samplers[s].values);
    }
  }
  ASSERT_EQ(a.images.size(), b.images.size());
  for (size_t i = 0; i < a.images.size(); ++i) ASSERT_EQ(a.images[i].encoded, b.images[i].encoded) << "image " << i;
}

struct Case {
  std::string name;
  std::vector<std::string> files;  // shared files copied side by side; the first is the model
  std::string saveAs;              // the extension saves use
};

class RepeatedSaves : public ::testing::TestWithParam<Case> {};

TEST_P(RepeatedSaves, DoNotGrowAndReloadTheSame) {
  const Case& c = GetParam();
  const fs::path dir = scratch(c.name);
  uint64_t sourceBytes = 0;
  for (const auto& f : c.files) {
    fs::copy_file(shared(f), dir / fs::path(f).filename());
    sourceBytes += fs::file_size(shared(f));
  }
  const std::string model = (dir / fs::path(c.files[0]).filename()).string();

  // Saved unpainted (without the .bin and image beside a .gltf source when it becomes a .glb).
  {
    const auto t0 = std::chrono::steady_clock::now();
    auto src = readSourceFile(model);
    ASSERT_TRUE(src);
    const double readMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    Warnings w;
    auto m = importSource(*src, w);
    ASSERT_TRUE(m) << m.error().message;
    const std::string out = (dir / ("unpainted" + c.saveAs)).string();
    SaveReport report;
    ASSERT_TRUE(saveEdited(*src, *m, out, &report));
    EXPECT_TRUE(report.compaction.keptAllBecause.empty()) << report.compaction.keptAllBecause;
    const uint64_t size = fs::file_size(out);
    std::printf("%s: source %llu bytes (kept in memory: %zu bytes, read and hashed in %.1f ms), unpainted save %llu "
                "bytes; dropped %zu accessors, %zu views\n",
                c.name.c_str(), static_cast<unsigned long long>(sourceBytes), src->memoryBytes(), readMs,
                static_cast<unsigned long long>(size), report.compaction.accessorsDropped, report.compaction.viewsDropped);
    if (c.saveAs == ".glb") {
      EXPECT_LE(size, sourceBytes * 103 / 100);
    }
    expectSameModel(*m, importOf(out), "unpainted");
  }

  // Save, reload, paint, save: ten times over the same file. Each reload is compared with the
  // model the round before saved.
  std::string path = model;
  const std::string target = (dir / ("painted" + c.saveAs)).string();
  uint64_t first = 0;
  Model saved;
  for (int round = 0; round <= 10; ++round) {
    auto src = readSourceFile(path);
    ASSERT_TRUE(src);
    Warnings w;
    auto m = importSource(*src, w);
    ASSERT_TRUE(m) << m.error().message;
    if (round > 0) expectSameModel(saved, *m, "reloaded after round " + std::to_string(round - 1));
    if (round == 10 || ::testing::Test::HasFatalFailure()) break;
    paintRound(*m, round);
    ASSERT_TRUE(saveEdited(*src, *m, target));
    path = target;
    const uint64_t size = fs::file_size(target);
    if (round == 0) first = size;
    EXPECT_LE(size, first + first / 100) << "round " << round;
    EXPECT_GE(size, first - first / 100) << "round " << round;
    saved = std::move(*m);
  }
  std::printf("%s: ten painted saves, first %llu bytes, last %llu bytes\n", c.name.c_str(),
              static_cast<unsigned long long>(first), static_cast<unsigned long long>(fs::file_size(target)));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    SharedModels, RepeatedSaves,
    ::testing::Values(Case{"CesiumMan_glb", {"assets/CesiumMan/CesiumMan.glb"}, ".glb"},
                      Case{"CesiumMan_gltf_to_glb",
                           {"assets/CesiumMan/glTF/CesiumMan.gltf", "assets/CesiumMan/glTF/CesiumMan_data.bin",
                            "assets/CesiumMan/glTF/CesiumMan_img0.jpg"},
                           ".glb"},
                      Case{"CesiumMan_gltf_beside",
                           {"assets/CesiumMan/glTF/CesiumMan.gltf", "assets/CesiumMan/glTF/CesiumMan_data.bin",
                            "assets/CesiumMan/glTF/CesiumMan_img0.jpg"},
                           ".gltf"},
                      Case{"RiggedFigure", {"assets/RiggedFigure/RiggedFigure.glb"}, ".glb"},
                      Case{"Godette_vrm", {"real-world/Godette/Godette_vrm_v4.vrm"}, ".vrm"}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(RepeatedSaves, AGltfBesideItsSourceStillNamesTheBin) {
  const fs::path dir = scratch("beside");
  for (const char* f : {"CesiumMan.gltf", "CesiumMan_data.bin", "CesiumMan_img0.jpg"})
    fs::copy_file(shared(std::string("assets/CesiumMan/glTF/") + f), dir / f);
  const std::string model = (dir / "CesiumMan.gltf").string();
  auto src = readSourceFile(model);
  ASSERT_TRUE(src);
  EXPECT_EQ(src->resources.size(), 2u);
  Warnings w;
  auto m = importSource(*src, w);
  ASSERT_TRUE(m);
  paintRound(*m, 0);
  ASSERT_TRUE(saveEdited(*src, *m, model));
  std::ifstream in(model);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"uri\": \"CesiumMan_data.bin\""), std::string::npos);
  EXPECT_NE(text.find("\"uri\": \"CesiumMan_img0.jpg\""), std::string::npos);
  expectSameModel(*m, importOf(model), "saved over itself");
  fs::remove_all(dir);
}

// ---- the source as loaded

void writeBytes(const fs::path& p, const Bytes& b) {
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

TEST(SourceFile, ChangedTouchedAndDeletedAreToldApart) {
  const fs::path dir = scratch("fingerprint");
  const fs::path model = dir / "CesiumMan.glb";
  fs::copy_file(shared("assets/CesiumMan/CesiumMan.glb"), model);
  auto src = readSourceFile(model.string());
  ASSERT_TRUE(src);
  EXPECT_EQ(compareWithDisk(*src), DiskState::Same);
  // The same bytes written again (a touch, a copy over itself): no change.
  fs::last_write_time(model, fs::last_write_time(model) + std::chrono::hours(1));
  EXPECT_EQ(compareWithDisk(*src), DiskState::Same);
  // One byte different, same size.
  Bytes b = src->bytes;
  b[b.size() / 2] ^= 1;
  writeBytes(model, b);
  EXPECT_EQ(compareWithDisk(*src), DiskState::Changed);
  b.pop_back();
  writeBytes(model, b);
  EXPECT_EQ(compareWithDisk(*src), DiskState::Changed);
  fs::remove(model);
  EXPECT_EQ(compareWithDisk(*src), DiskState::Missing);
  fs::remove_all(dir);
}

TEST(SourceFile, ASaveRebuildsFromTheLoadedBytesWhateverTheDiskHoldsNow) {
  const fs::path dir = scratch("rebuild");
  for (const char* f : {"CesiumMan.gltf", "CesiumMan_data.bin", "CesiumMan_img0.jpg"})
    fs::copy_file(shared(std::string("assets/CesiumMan/glTF/") + f), dir / f);
  const std::string model = (dir / "CesiumMan.gltf").string();
  auto src = readSourceFile(model);
  ASSERT_TRUE(src);
  Warnings w;
  auto m = importSource(*src, w);
  ASSERT_TRUE(m);
  paintRound(*m, 3);
  // Someone replaces the model with another one and zeroes the .bin beside it.
  fs::copy_file(shared("assets/RiggedSimple/RiggedSimple.glb"), model, fs::copy_options::overwrite_existing);
  writeBytes(dir / "CesiumMan_data.bin", Bytes(fs::file_size(dir / "CesiumMan_data.bin"), 0));
  EXPECT_EQ(compareWithDisk(*src), DiskState::Changed);
  const std::string beside = (dir / "saved.gltf").string();
  SaveReport report;
  ASSERT_TRUE(saveEdited(*src, *m, beside, &report));
  ASSERT_EQ(report.notes.size(), 1u);
  EXPECT_NE(report.notes[0].find("CesiumMan_data.bin changed on disk"), std::string::npos);
  expectSameModel(*m, importOf(beside), "beside, with the .bin changed");
  // The source deleted altogether: a .glb elsewhere still has everything.
  fs::remove(model);
  const std::string elsewhere = (scratch("rebuild-elsewhere") / "saved.glb").string();
  SaveReport saved;
  ASSERT_TRUE(saveEdited(*src, *m, elsewhere, &saved));
  expectSameModel(*m, importOf(elsewhere), "elsewhere, source deleted");
  // The next source is what was written: the disk holds it, and a .glb names no file beside it.
  const SourceFile next = savedSource(*src, elsewhere, saved.written);
  EXPECT_EQ(next.path, elsewhere);
  EXPECT_EQ(compareWithDisk(next), DiskState::Same);
  EXPECT_TRUE(next.resources.empty());
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace skin
