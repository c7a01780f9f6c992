// The main menu: files, edits, view toggles and help. Shortcuts shown here are handled by the
// viewer's keyboard code, which calls the same actions.
#include <imgui.h>

#include <filesystem>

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
    const char* rows[][2] = {
        {"Left drag (empty space)", "orbit"},
        {"Middle drag, Shift+left drag", "pan"},
        {"Wheel", "zoom"},
        {"F", "frame the selected joint, or the model"},
        {"Click a joint", "select it"},
        {"Left drag a joint (Rotate tool)", "rotate about the view axis"},
        {"  ... holding X, Y or Z", "about the joint's own axis"},
        {"  ... holding Alt, or mode Trackball", "trackball"},
        {"Left drag a joint (IK tool)", "drag it; its parents follow"},
        {"R / I", "Rotate tool / IK tool"},
        {"Escape during a drag", "cancel it"},
        {"Ctrl+Z, Ctrl+Shift+Z (Ctrl+Y)", "undo, redo"},
        {"Space", "play / pause"},
        {"K", "set a key at the current time"},
        {"S / D", "split view / difference view"},
        {"Ctrl+O", "open a model (or drop a file on the window)"},
        {"W", "weight paint mode: left drag paints, right drag orbits"},
        {"Ctrl+click (paint mode)", "select the joint under the cursor"},
        {"Ctrl+S", "save the model with its weights"},
    };
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
      for (auto& r : rows) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(r[0]);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(r[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace

void menuBar(ViewerState& s, UiState& ui) {
  if (ImGui::BeginMainMenuBar()) {
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open...", "Ctrl+O")) openBrowser(ui, BrowseFor::OpenModel, startFolder(s));
      if (ImGui::BeginMenu("Open Recent", !s.settings.recentFiles.empty())) {
        for (const auto& f : s.settings.recentFiles)
          if (ImGui::MenuItem(f.c_str())) s.pendingOpen = f;
        ImGui::EndMenu();
      }
      if (ImGui::MenuItem("Open the candy-wrapper rig")) s.pendingOpen = ":candy_wrapper";
      ImGui::Separator();
      if (ImGui::MenuItem("Save", "Ctrl+S")) s.saveRequested = true;
      if (ImGui::MenuItem("Save As...")) openBrowser(ui, BrowseFor::SaveModel, startFolder(s));
      ImGui::Separator();
      if (ImGui::MenuItem("Load Pose...")) openBrowser(ui, BrowseFor::LoadPose, ".");
      if (ImGui::MenuItem("Save Pose...")) openBrowser(ui, BrowseFor::SavePose, ".");
      if (ImGui::MenuItem("Export Keys...", nullptr, false, !s.recorded.channels.empty()))
        openBrowser(ui, BrowseFor::ExportKeys, ".");
      ImGui::Separator();
      if (ImGui::MenuItem("Quit", "Ctrl+Q")) s.quitRequested = true;
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      std::string u = "Undo " + s.history.undoLabel(), r = "Redo " + s.history.redoLabel();
      if (ImGui::MenuItem(u.c_str(), "Ctrl+Z", false, s.history.canUndo())) undo(s);
      if (ImGui::MenuItem(r.c_str(), "Ctrl+Shift+Z", false, s.history.canRedo())) redo(s);
      ImGui::Separator();
      if (ImGui::MenuItem("Reset Joint", nullptr, false, s.selected >= 0)) resetJoint(s);
      if (ImGui::MenuItem("Reset Pose to Rest")) resetToRest(s);
      if (ImGui::MenuItem("Reset to Bind Pose", nullptr, false, !s.doc.model.skins.empty())) resetToBind(s);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      if (ImGui::MenuItem("Single View", nullptr, s.view.viewportCount == 1)) s.view.viewportCount = 1;
      if (ImGui::MenuItem("Split View (two methods)", "S", s.view.viewportCount == 2)) s.view.viewportCount = 2;
      if (ImGui::MenuItem("Four Views (2x2)", nullptr, s.view.viewportCount == 4)) s.view.viewportCount = 4;
      ImGui::MenuItem("Difference View", "D", &s.view.difference);
      ImGui::MenuItem("Skeleton", nullptr, &s.view.skeleton);
      ImGui::MenuItem("Grid", nullptr, &s.view.grid);
      if (ImGui::MenuItem("Frame", "F")) s.frameRequested = true;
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
