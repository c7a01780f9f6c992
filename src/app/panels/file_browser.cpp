// File > Open and the pose/key dialogs: an ImGui file browser (the chosen libraries have no
// native dialog). A folder field, the folder's subfolders and matching files, recent files for
// Open, a name field for saves, and a confirmation before replacing a file.
#include <imgui.h>

#include <cstring>
#include <filesystem>

#include "app/actions.h"
#include "app/file_requests.h"
#include "app/keying.h"
#include "app/motion_import.h"
#include "app/panels/panels.h"
#include "app/sweeping.h"
#include "core/gltf/file_types.h"

namespace skin::app::ui {
namespace {

const char* titleOf(BrowseFor p) {
  switch (p) {
    case BrowseFor::OpenModel: return "Open Model";
    case BrowseFor::LoadPose: return "Load Pose";
    case BrowseFor::SavePose: return "Save Pose";
    case BrowseFor::ExportKeys: return "Export Keys";
    case BrowseFor::SaveModel: return "Save Model As";
    case BrowseFor::SaveSweepCsv: return "Save Sweep Table";
    case BrowseFor::SaveSweepPlot: return "Save Sweep Plot";
    case BrowseFor::ImportMotion: return "Import Motion (BVH)";
    case BrowseFor::LoadJointMap: return "Load Joint Map";
    case BrowseFor::SaveJointMap: return "Save Joint Map";
    case BrowseFor::None: break;
  }
  return "";
}

bool isSave(BrowseFor p) {
  return p == BrowseFor::SavePose || p == BrowseFor::ExportKeys || p == BrowseFor::SaveModel || p == BrowseFor::SaveSweepCsv ||
         p == BrowseFor::SaveSweepPlot || p == BrowseFor::SaveJointMap;
}

std::vector<std::string> extensionsOf(BrowseFor p) {
  if (p == BrowseFor::OpenModel) return openableExtensions();
  if (p == BrowseFor::SaveModel) return modelFileExtensions();
  if (p == BrowseFor::SaveSweepCsv) return {".csv"};
  if (p == BrowseFor::ImportMotion) return {".bvh"};
  if (p == BrowseFor::SaveSweepPlot) return {".png"};
  return {".json"};
}

void setFolder(FileBrowserState& b, const std::string& folder) {
  b.folder = folder;
  std::snprintf(b.folderText, sizeof b.folderText, "%s", folder.c_str());
  b.stale = true;
}

// Carries the chosen file out; returns true when the dialog may close.
bool accept(ViewerState& s, UiState& ui, FileBrowserState& b, const std::string& path, bool confirmed) {
  switch (b.purpose) {
    case BrowseFor::OpenModel: {
      ActionContext c{s, ui, nullptr};
      requestAction(c, "open-asking", path);  // the window opens it after the panels are drawn
      return true;
    }
    case BrowseFor::LoadPose:
      if (Status st = loadPoseFile(s, path); !st) s.error = st.error().message;
      return true;
    case BrowseFor::ImportMotion:
      if (Status st = importMotion(s, path); !st) s.error = st.error().message;
      return true;
    case BrowseFor::LoadJointMap:
      if (Status st = loadMotionMap(s, path); !st) s.error = st.error().message;
      return true;
    case BrowseFor::SaveJointMap: {
      if (std::filesystem::path(path).extension() != ".json") return accept(s, ui, b, path + ".json", confirmed);
      std::error_code ec;
      if (!confirmed && std::filesystem::exists(path, ec)) {
        b.confirmOverwrite = path;
        b.askReplace = true;
        return false;
      }
      if (Status st = saveMotionMap(s, path); !st) s.error = st.error().message;
      else s.info = "Saved the joint map to " + path;
      return true;
    }
    case BrowseFor::SaveModel: {
      const ModelFileType* type = modelFileTypeOf(path);
      if (!type || !type->writable) return accept(s, ui, b, path + ".glb", confirmed);
      std::error_code ec;
      if (!confirmed && std::filesystem::exists(path, ec)) {
        b.confirmOverwrite = path;
        b.askReplace = true;
        return false;
      }
      saveDocumentAs(s, ui, path);
      return true;
    }
    case BrowseFor::SavePose:
    case BrowseFor::ExportKeys: {
      if (std::filesystem::path(path).extension() != ".json") {
        // Poses and keys are JSON: a name without the extension gets it, nothing else is written.
        const std::string withJson = std::filesystem::path(path).extension().empty() ? path + ".json" : "";
        if (withJson.empty()) {
          s.error = path + ": poses and keys are saved as .json files";
          return true;
        }
        return accept(s, ui, b, withJson, confirmed);
      }
      std::error_code ec;
      if (!confirmed && std::filesystem::exists(path, ec)) {
        b.confirmOverwrite = path;
        b.askReplace = true;
        return false;
      }
      Status st = b.purpose == BrowseFor::SavePose ? savePoseFile(s, path, true) : exportKeys(s, path);
      if (!st) s.error = st.error().message;
      else if (b.purpose == BrowseFor::ExportKeys) s.info = "Exported keys to " + path;
      return true;
    }
    case BrowseFor::SaveSweepCsv:
    case BrowseFor::SaveSweepPlot: {
      const bool csv = b.purpose == BrowseFor::SaveSweepCsv;
      const std::string extension = csv ? ".csv" : ".png";
      if (std::filesystem::path(path).extension() != extension)
        return accept(s, ui, b, path + extension, confirmed);
      std::error_code ec;
      if (!confirmed && std::filesystem::exists(path, ec)) {
        b.confirmOverwrite = path;
        b.askReplace = true;
        return false;
      }
      Status st = csv ? saveSweepCsv(s, path, true) : saveSweepPlot(s, path, true);
      if (!st) s.error = st.error().message;
      else s.info = (csv ? "Saved the sweep's table to " : "Saved the sweep's plot to ") + path;
      return true;
    }
    case BrowseFor::None: break;
  }
  return true;
}

}  // namespace

void openBrowser(UiState& ui, BrowseFor purpose, const std::string& startFolder) {
  auto& b = ui.browser;
  b.purpose = purpose;
  b.justOpened = true;
  b.confirmOverwrite.clear();
  // Absolute, so the folder field says where it is; the last folder used is kept.
  std::error_code ec;
  const std::string wanted = b.folder.empty() || b.folder == "." ? startFolder : b.folder;
  const auto absolute = std::filesystem::absolute(wanted, ec);
  setFolder(b, ec ? wanted : absolute.lexically_normal().string());
  // A name typed for one purpose never carries over to another (a model's name offered to
  // Save Pose would replace the model with JSON).
  if (purpose != b.lastPurpose) {
    b.fileName[0] = 0;
    if (isSave(purpose))
      std::snprintf(b.fileName, sizeof b.fileName, "%s",
                    purpose == BrowseFor::SavePose        ? "pose.json"
                    : purpose == BrowseFor::SaveModel     ? "painted.glb"
                    : purpose == BrowseFor::SaveJointMap  ? "joint_map.json"
                    : purpose == BrowseFor::SaveSweepCsv  ? "sweep.csv"
                    : purpose == BrowseFor::SaveSweepPlot ? "sweep.png"
                                                          : "keys.json");
  }
  b.lastPurpose = purpose;
}

void fileBrowser(ViewerState& s, UiState& ui) {
  auto& b = ui.browser;
  if (b.purpose == BrowseFor::None) return;
  const char* title = titleOf(b.purpose);
  if (b.justOpened) {
    ImGui::OpenPopup(title);
    b.justOpened = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowSize(ImVec2(std::min(640.0f * ui.uiScale, display.x * 0.9f), std::min(480.0f * ui.uiScale, display.y * 0.9f)),
                           ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  bool open = true;
  if (!ImGui::BeginPopupModal(title, &open)) {
    if (!open) b.purpose = BrowseFor::None;
    return;
  }
  if (b.stale) {
    auto listed = listFolder(b.folder, extensionsOf(b.purpose));
    b.entries = listed ? *listed : std::vector<FolderEntry>{};
    b.listError = listed ? "" : listed.error().message;
    b.stale = false;
  }
  if (ImGui::Button("Up")) setFolder(b, parentFolder(b.folder));
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  if (ImGui::InputText("##folder", b.folderText, sizeof b.folderText, ImGuiInputTextFlags_EnterReturnsTrue))
    setFolder(b, b.folderText);
  rememberWidget(ui, "browser-folder");
  bool done = false;
  std::string chosen;
  const float footer = ImGui::GetFrameHeightWithSpacing() * (isSave(b.purpose) ? 2.2f : 1.2f);
  if (b.purpose == BrowseFor::OpenModel && !s.settings.recentFiles.empty()) {
    if (ImGui::TreeNodeEx("Recent", ImGuiTreeNodeFlags_DefaultOpen)) {
      for (const auto& f : s.settings.recentFiles)
        if (ImGui::Selectable(f.c_str())) chosen = f;
      ImGui::TreePop();
    }
  }
  ImGui::BeginChild("entries", ImVec2(0, -footer), true);
  if (!b.listError.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", b.listError.c_str());
  for (const auto& e : b.entries) {
    const std::string label = e.isFolder ? "[" + e.name + "]" : e.name;
    if (ImGui::Selectable(label.c_str(), !e.isFolder && e.name == b.fileName, ImGuiSelectableFlags_AllowDoubleClick)) {
      // Folders open on a double click, like files, so the click after it never lands on an
      // entry of the folder just opened.
      if (e.isFolder) {
        if (ImGui::IsMouseDoubleClicked(0)) {
          setFolder(b, joinPath(b.folder, e.name));
          break;  // the list is re-read next frame
        }
        continue;
      }
      std::snprintf(b.fileName, sizeof b.fileName, "%s", e.name.c_str());
      if (ImGui::IsMouseDoubleClicked(0)) chosen = joinPath(b.folder, e.name);
    }
    rememberWidget(ui, "browser:" + e.name);
    if (!e.isFolder) {
      ImGui::SameLine(ImGui::GetWindowWidth() - 90 * ui.uiScale);
      ImGui::TextDisabled("%s", formatBytes(e.bytes).c_str());
    }
  }
  if (b.entries.empty() && b.listError.empty())
    ImGui::TextDisabled("%s", b.purpose == BrowseFor::OpenModel || b.purpose == BrowseFor::SaveModel
                                  ? ("No " + modelFileList() + " files here").c_str()
                                  : "No .json files here");
  ImGui::EndChild();
  if (isSave(b.purpose)) {
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputText("##name", b.fileName, sizeof b.fileName, ImGuiInputTextFlags_EnterReturnsTrue) && b.fileName[0])
      chosen = joinPath(b.folder, b.fileName);
    rememberWidget(ui, "browser-name");
  }
  ImGui::BeginDisabled(!b.fileName[0]);
  if (ImGui::Button(isSave(b.purpose) ? "Save" : "Open", ImVec2(90 * ui.uiScale, 0))) chosen = joinPath(b.folder, b.fileName);
  rememberWidget(ui, "browser-accept");
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(90 * ui.uiScale, 0))) done = true;
  // Escape cancels, as in any dialog (unless the replace question is up: it answers that).
  if (b.confirmOverwrite.empty() && ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) done = true;
  if (!chosen.empty()) done = accept(s, ui, b, chosen, false);

  if (b.askReplace) {
    ImGui::OpenPopup("Replace file?");
    b.askReplace = false;
  }
  if (ImGui::BeginPopupModal("Replace file?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s already exists.", b.confirmOverwrite.c_str());
    ImGui::Text("Replace it?");
    if (ImGui::Button("Replace")) {
      done = accept(s, ui, b, b.confirmOverwrite, true);
      b.confirmOverwrite.clear();
      ImGui::CloseCurrentPopup();
    }
    rememberWidget(ui, "replace");
    ImGui::SameLine();
    if (ImGui::Button("Keep it")) {
      b.confirmOverwrite.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
  if (done || !open) {
    b.purpose = BrowseFor::None;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace skin::app::ui
