#include "app/file_requests.h"

#include <filesystem>

#include "app/actions.h"
#include "app/autosave.h"
#include "app/panels/panels.h"

namespace skin::app {
namespace {

namespace fs = std::filesystem;

bool sameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  return a == b || fs::weakly_canonical(fs::absolute(a, ec), ec) == fs::weakly_canonical(fs::absolute(b, ec), ec);
}

// Whether writing `path` must ask first: it is the document's own file, and that changed.
bool askFirst(ViewerState& s, UiState& ui, const std::string& path, bool saveAs) {
  if (s.path.empty() || !sameFile(path, s.path) || sourceOnDisk(s) != DiskState::Changed) return false;
  ui.sourceChanged = {path, saveAs};
  return true;
}

void writeOwnFile(ViewerState& s) {
  if (Status st = saveModel(s, s.path); !st) s.error = st.error().message;
  else removeAutosaveOf(s, s.path);
}

void writeAs(ViewerState& s, const std::string& path) {
  const std::string before = s.path;
  if (Status st = saveModel(s, path); !st) {
    s.error = st.error().message;
    return;
  }
  removeAutosaveOf(s, before);
  // A recovered copy, now saved where it belongs, is not offered again.
  if (before.rfind(autosaveFolder(), 0) == 0) removeRecovery({before, "", ""});
  std::error_code ec;
  const auto absolute = fs::absolute(path, ec);
  s.settings.addRecent(ec ? path : absolute.lexically_normal().string());
}

}  // namespace

void saveDocument(ViewerState& s, UiState& ui) {
  if (s.path.empty()) ui::openBrowser(ui, BrowseFor::SaveModel, ".");
  else if (!askFirst(s, ui, s.path, false)) writeOwnFile(s);
}

void saveDocumentAs(ViewerState& s, UiState& ui, const std::string& path) {
  if (!askFirst(s, ui, path, true)) writeAs(s, path);
}

void continueAfterSave(ViewerState& s, UiState& ui) {
  UiState::AfterSave& a = ui.afterSave;
  if (!a.pending || ui.browser.purpose != BrowseFor::None || !ui.sourceChanged.target.empty() || !s.error.empty()) return;
  if (!unsavedEdits(s)) {
    const UiState::AfterSave done = a;
    a = {};
    ActionContext c{s, ui, nullptr};
    if (done.open.empty()) requestAction(c, "discard-and-quit");
    else requestAction(c, "discard-and-open", done.open);
    return;
  }
  const bool modelUnsaved = s.weightsModified || s.animationsModified;
  if (modelUnsaved && !a.modelTried) {
    a.modelTried = true;
    saveDocument(s, ui);
    return;
  }
  if (!modelUnsaved && s.poseEditsUnsaved && !a.poseTried) {
    a.poseTried = true;
    ui::openBrowser(ui, BrowseFor::SavePose, ".");
    return;
  }
  // A save was cancelled or failed: nothing is dropped, and the open or quit does not happen.
  a = {};
  s.info = "Not continued: some edits are still unsaved";
}

Status answerSourceChanged(ViewerState& s, UiState& ui, const std::string& answer) {
  if (ui.sourceChanged.target.empty()) return Error{"no question about a file changed on disk is open"};
  if (answer != "overwrite" && answer != "save-as" && answer != "cancel")
    return Error{"source-changed needs overwrite, save-as or cancel"};
  const SourceChangedQuestion q = ui.sourceChanged;
  ui.sourceChanged = {};
  if (answer == "overwrite") {
    if (q.saveAs) writeAs(s, q.target);
    else writeOwnFile(s);
  } else if (answer == "save-as") {
    const fs::path folder = fs::path(q.target).parent_path();
    ui::openBrowser(ui, BrowseFor::SaveModel, folder.empty() ? "." : folder.string());
  } else {
    s.info = "Not saved: " + fs::path(q.target).filename().string() + " was left as it is on disk";
  }
  return Ok{};
}

}  // namespace skin::app
