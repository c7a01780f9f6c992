// Autosave on its own thread: the copy it writes is the model as it was when it started (a
// stroke after the start does not leak into it), its outcome lands in the status note when
// polled, recovery finds it, and removing the copy after a save waits for a write in progress.
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "app/autosave.h"
#include "app/viewer_state.h"
#include "core/gltf/import.h"
#include "core/paint/influences.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

struct AutosaveInBackground : ::testing::Test {
  void SetUp() override {
    dir = fs::temp_directory_path() / ("skinlab-autosave-job-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);
    model = (dir / "model.glb").string();
    fs::copy_file(std::string(SKINLAB_SHARED_DIR) + "/assets/CesiumMan/CesiumMan.glb", model);
    auto loaded = app::loadModelFile(model);
    ASSERT_TRUE(loaded) << loaded.error().message;
    app::adoptModel(s, std::move(*loaded), model);
  }
  void TearDown() override { fs::remove_all(dir); }
  Primitive& prim() { return s.doc.model.meshes[0].primitives[0]; }

  fs::path dir;
  std::string model;
  app::ViewerState s;
};

TEST_F(AutosaveInBackground, WritesTheModelAsItWasWhenItStarted) {
  paint::write(prim(), 0, {{17, 1.0f}});  // painted before the autosave starts
  app::weightsChanged(s);
  s.weightsModified = true;
  app::startAutosave(s);
  ASSERT_NE(s.autosaveJob, nullptr);
  paint::write(prim(), 1, {{17, 1.0f}});  // after: not in this copy
  app::weightsChanged(s);
  app::finishAutosave(s);
  EXPECT_EQ(s.autosaveJob, nullptr);
  EXPECT_EQ(s.autosaveNote, "autosaved");

  const auto found = app::findRecoveries();
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(fs::path(found[0].source), fs::absolute(model).lexically_normal());
  Warnings w;
  auto copy = importGltf(found[0].copy, w);
  ASSERT_TRUE(copy.ok()) << copy.error().message;
  const Primitive& saved = copy->meshes[0].primitives[0];
  EXPECT_EQ(paint::read(saved, 0), (paint::Influences{{17, 1.0f}}));
  EXPECT_NE(paint::read(saved, 1), (paint::Influences{{17, 1.0f}}));
}

TEST_F(AutosaveInBackground, RemovingTheCopyWaitsForAWriteInProgress) {
  paint::write(prim(), 0, {{17, 1.0f}});
  app::weightsChanged(s);
  s.weightsModified = true;
  app::startAutosave(s);
  app::removeAutosaveOf(s, model);  // as after a save: the running write must not put it back
  EXPECT_EQ(s.autosaveJob, nullptr);
  EXPECT_TRUE(app::findRecoveries().empty());
}

}  // namespace
}  // namespace skin
