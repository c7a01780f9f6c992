// The main menu: files, edits, view toggles and help. Shortcuts shown here are handled by the
// viewer's keyboard code, which calls the same actions.
#include <imgui.h>

#include <filesystem>

#include "app/actions.h"
#include "app/keymap.h"
#include "app/panels/panels.h"

namespace skin::app::ui {
namespace {

std::string startFolder(const ViewerState& s) {
  if (!s.path.empty()) {
    auto parent = std::filesystem::path(s.path).parent_path();
    if (!parent.empty()) return parent.string();
  }
  return ".";
}

void helpWindow(UiState& ui) {
  if (!ui.showHelp) return;
  ImGui::SetNextWindowSize(ImVec2(460 * ui.uiScale, 0), ImGuiCond_FirstUseEver);
  if (ImGui::Begin("Controls", &ui.showHelp)) {
    // The mouse here; the keys from the shortcut table, so the two never disagree.
    std::vector<std::pair<std::string, std::string>> rows = {
        {"Left drag (empty space)", "orbit"},
        {"Middle drag, Shift+left drag", "pan"},
        {"Wheel", "zoom toward the point under the cursor"},
        {"Left drag (paint mode)", "paint; right drag orbits"},
        {"Click a joint", "select it"},
        {"Left drag a joint (Rotate tool)", "rotate about the view axis"},
        {"  ... holding X, Y or Z", "about the joint's own axis"},
        {"  ... holding Alt, or mode Trackball", "trackball"},
        {"Left drag a joint (IK tool)", "drag it; its parents follow"},
        {"Escape during a drag", "cancel it"},
        {"Ctrl+click (paint mode)", "select the joint under the cursor"},
    };
    for (const auto& k : keyBindings()) rows.emplace_back(k.keys, k.help);
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      // The keys as wide as they are, the help taking the rest (and wrapping in it).
      ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed);
      ImGui::TableSetupColumn("does", ImGuiTableColumnFlags_WidthStretch);
      for (auto& r : rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(r.first.c_str());
        ImGui::TableSetColumnIndex(1);
        ImGui::TextWrapped("%s", r.second.c_str());  // wraps at the window's edge, never cut
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace

void menuBar(ViewerState& s, UiState& ui) {
  // Menu items run the same named actions as the shortcuts and scripts.
  ActionContext c{s, ui, nullptr};
  auto run = [&](const char* action, const std::string& argument = "") {
    if (Status st = requestAction(c, action, argument); !st) s.info = st.error().message;
  };
  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open...", "Ctrl+O")) openBrowser(ui, BrowseFor::OpenModel, startFolder(s));
      if (ImGui::BeginMenu("Open Recent", !s.settings.recentFiles.empty())) {
        for (const auto& f : s.settings.recentFiles)
          if (ImGui::MenuItem(f.c_str())) run("open-asking", f);
        ImGui::EndMenu();
      }
      if (ImGui::MenuItem("Open the candy-wrapper rig")) run("open-asking", ":candy_wrapper");
      ImGui::Separator();
      // A model whose compression was decoded is written uncompressed: said before and after.
      const std::string note = compressionNote(s.doc.model);
      if (ImGui::MenuItem("Save", "Ctrl+S")) run("save");
      if (!note.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("Will be %s", note.c_str());
      if (ImGui::MenuItem("Save As...")) openBrowser(ui, BrowseFor::SaveModel, startFolder(s));
      if (!note.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("Will be %s", note.c_str());
      ImGui::Separator();
      if (ImGui::MenuItem("Load Pose...")) openBrowser(ui, BrowseFor::LoadPose, ".");
      if (ImGui::MenuItem("Save Pose...")) openBrowser(ui, BrowseFor::SavePose, ".");
      if (ImGui::MenuItem("Export Keys...", nullptr, false, currentAnimation(s) != nullptr))
        openBrowser(ui, BrowseFor::ExportKeys, ".");
      if (ImGui::MenuItem("Import Motion...", nullptr, false, !s.doc.model.skins.empty()))
        openBrowser(ui, BrowseFor::ImportMotion, ".");
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("A BVH motion capture retargeted onto this rig as a new clip");
      ImGui::Separator();
      if (ImGui::MenuItem("Quit", "Ctrl+Q")) run("quit");
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      std::string u = "Undo " + s.history.undoLabel(), r = "Redo " + s.history.redoLabel();
      if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, s.history.canUndo())) run("undo");
      if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, s.history.canRedo())) run("redo");
      ImGui::Separator();
      if (ImGui::MenuItem("Reset Joint", nullptr, false, isPosable(s, s.selected))) run("reset", "joint");
      if (ImGui::MenuItem("Reset Pose to Rest")) run("reset", "rest");
      if (ImGui::MenuItem("Reset to Bind Pose", nullptr, false, !s.doc.model.skins.empty())) run("reset", "bind");
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      if (ImGui::MenuItem("Single View", nullptr, s.view.viewportCount == 1)) run("viewports", "1");
      if (ImGui::MenuItem("Split View (two methods)", "S", s.view.viewportCount == 2)) run("viewports", "2");
      if (ImGui::MenuItem("Four Views (2x2)", nullptr, s.view.viewportCount == 4)) run("viewports", "4");
      if (ImGui::MenuItem("Difference View", "D", s.view.difference)) run("difference");
      if (ImGui::MenuItem("Skeleton", nullptr, s.view.skeleton)) run("skeleton");
      if (ImGui::MenuItem("Grid", nullptr, s.view.grid)) run("grid");
      if (ImGui::MenuItem("Frame", "F")) run("frame");
      if (ImGui::MenuItem("Front View", "Home")) run("front");
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Help")) {
      ImGui::MenuItem("Controls", nullptr, &ui.showHelp);
      ImGui::EndMenu();
    }
    ImGui::EndMainMenuBar();
  }
  helpWindow(ui);
}

}  // namespace skin::app::ui
