// Save and a model file changed on disk since it was loaded: the question comes first and
// nothing is written until it is answered (cancel, save-as, overwrite), Save As elsewhere never
// asks, a deleted source is saved again from the bytes kept at load, and the popup shows on
// ImGui's null backend.
#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/actions.h"
#include "app/file_requests.h"
#include "app/panels/panels.h"
#include "core/gltf/import.h"

namespace skin {
namespace {

namespace fs = std::filesystem;

struct SourceChanged : ::testing::Test {
  void SetUp() override {
    dir = fs::temp_directory_path() / ("skinlab-source-changed-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    setenv("XDG_CONFIG_HOME", (dir / "config").c_str(), 1);  // autosave copies land here
    model = (dir / "model.glb").string();
    fs::copy_file(std::string(SKINLAB_SHARED_DIR) + "/assets/CesiumMan/CesiumMan.glb", model);
    auto loaded = app::loadModelFile(model);
    ASSERT_TRUE(loaded) << loaded.error().message;
    app::adoptModel(s, std::move(*loaded), model);
    // A painted weight: vertex 0 fully on the skin's joint 17 (it was not).
    Primitive& prim = s.doc.model.meshes[0].primitives[0];
    ASSERT_NE(paint::read(prim, 0).front().joint, 17);
    paint::write(prim, 0, {{17, 1.0f}});
    app::weightsChanged(s);
    s.weightsModified = true;
  }
  void TearDown() override { fs::remove_all(dir); }

  // Another program writes the file.
  void replaceBehindTheViewersBack() {
    fs::copy_file(std::string(SKINLAB_SHARED_DIR) + "/assets/RiggedSimple/RiggedSimple.glb", model,
                  fs::copy_options::overwrite_existing);
  }
  uint16_t firstJointOnDisk() {
    Warnings w;
    auto m = importGltf(model, w);
    EXPECT_TRUE(m);
    return m ? paint::read(m->meshes[0].primitives[0], 0).front().joint : 0;
  }
  size_t verticesOnDisk() {
    Warnings w;
    auto m = importGltf(model, w);
    return m ? m->meshes[0].primitives[0].vertexCount() : 0;
  }

  fs::path dir;
  std::string model;
  app::ViewerState s;
  app::UiState ui;
};

TEST_F(SourceChanged, AnUnchangedFileIsSavedWithoutAQuestion) {
  EXPECT_EQ(app::sourceOnDisk(s), DiskState::Same);
  app::saveDocument(s, ui);
  EXPECT_TRUE(ui.sourceChanged.target.empty());
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_FALSE(s.weightsModified);
  EXPECT_EQ(firstJointOnDisk(), 17);
  EXPECT_EQ(app::sourceOnDisk(s), DiskState::Same);  // what was written is the new source
}

TEST_F(SourceChanged, SaveAsksAndWritesNothingUntilAnswered) {
  replaceBehindTheViewersBack();
  EXPECT_EQ(app::sourceOnDisk(s), DiskState::Changed);
  const auto otherSize = fs::file_size(model);
  app::saveDocument(s, ui);
  EXPECT_EQ(ui.sourceChanged.target, model);
  EXPECT_TRUE(s.weightsModified);
  EXPECT_EQ(fs::file_size(model), otherSize);

  app::ActionContext c{s, ui, nullptr};
  ASSERT_TRUE(app::runAction(c, "source-changed", "cancel"));
  EXPECT_TRUE(ui.sourceChanged.target.empty());
  EXPECT_EQ(fs::file_size(model), otherSize);
  EXPECT_FALSE(app::runAction(c, "source-changed", "overwrite"));  // no question open

  app::saveDocument(s, ui);
  EXPECT_FALSE(app::runAction(c, "source-changed", "maybe"));
  ASSERT_TRUE(app::runAction(c, "source-changed", "save-as"));
  EXPECT_EQ(ui.browser.purpose, app::BrowseFor::SaveModel);
  EXPECT_EQ(fs::file_size(model), otherSize);
  ui.browser.purpose = app::BrowseFor::None;

  // The script path: `command save`, then the answer.
  ASSERT_TRUE(app::runAction(c, "save"));
  EXPECT_EQ(app::runQuery(c, "source_question"), "open");
  EXPECT_EQ(app::runQuery(c, "source_on_disk"), "changed");
  ASSERT_TRUE(app::runAction(c, "source-changed", "overwrite"));
  EXPECT_EQ(app::runQuery(c, "source_question"), "closed");
  EXPECT_EQ(app::runQuery(c, "source_on_disk"), "same");
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_FALSE(s.weightsModified);
  EXPECT_EQ(verticesOnDisk(), s.doc.model.meshes[0].primitives[0].vertexCount());
  EXPECT_EQ(firstJointOnDisk(), 17);
}

TEST_F(SourceChanged, SaveAsToTheSameFileAsksAndElsewhereDoesNot) {
  replaceBehindTheViewersBack();
  app::saveDocumentAs(s, ui, (fs::path(dir) / "." / "model.glb").string());  // the same file, spelled otherwise
  EXPECT_FALSE(ui.sourceChanged.target.empty());
  EXPECT_TRUE(ui.sourceChanged.saveAs);
  ui.sourceChanged = {};
  const std::string other = (dir / "other.glb").string();
  app::saveDocumentAs(s, ui, other);
  EXPECT_TRUE(ui.sourceChanged.target.empty());
  EXPECT_EQ(s.path, other);
  EXPECT_FALSE(s.weightsModified);
}

TEST_F(SourceChanged, ADeletedSourceIsSavedAgainFromTheLoadedBytes) {
  fs::remove(model);
  EXPECT_EQ(app::sourceOnDisk(s), DiskState::Missing);
  app::saveDocument(s, ui);  // nothing there to lose: no question
  EXPECT_TRUE(ui.sourceChanged.target.empty());
  EXPECT_TRUE(s.error.empty()) << s.error;
  EXPECT_EQ(firstJointOnDisk(), 17);
}

TEST_F(SourceChanged, ThePopupAsksOnTheNullBackend) {
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(1280, 800);
  io.IniFilename = nullptr;
  io.DeltaTime = 1.0f / 60.0f;
  unsigned char* pixels = nullptr;
  int w = 0, h = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  auto frame = [&] {
    ImGui::NewFrame();
    app::ui::drawPanels(s, ui);
    ImGui::Render();
  };
  replaceBehindTheViewersBack();
  app::saveDocument(s, ui);
  for (int i = 0; i < 3; ++i) frame();
  EXPECT_EQ(ui.prompt, "source-changed");
  EXPECT_TRUE(ui.widgets.count("source-overwrite"));
  // Answered by a script while it shows: it closes.
  app::ActionContext c{s, ui, nullptr};
  ASSERT_TRUE(app::runAction(c, "source-changed", "cancel"));
  for (int i = 0; i < 3; ++i) frame();
  EXPECT_EQ(ui.prompt, "none");
  ImGui::DestroyContext();
}

}  // namespace
}  // namespace skin
