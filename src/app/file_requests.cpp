#include "app/file_requests.h"

#include <filesystem>

#include "app/autosave.h"

namespace skin::app {

bool carryOutFileRequests(ActionContext& c) {
  ViewerState& s = c.s;
  bool fileChanged = false;
  if (!s.pendingOpen.empty() && c.host) {
    const std::string path = s.pendingOpen;
    s.pendingOpen.clear();
    // Unsaved edits: ask first (scripts meet the same question; `command open` skips it).
    if (unsavedEdits(s) && !s.discardConfirmed) {
      s.openAfterConfirm = path;
      c.ui.confirmQuit = true;
    } else {
      if (s.discardConfirmed) removeAutosaveOf(s.path);
      s.discardConfirmed = false;
      c.host->openModel(path);
    }
  }
  // Ctrl+S over the model's own file (Save As for the built-in rig), or the dialog's choice.
  if (s.saveRequested) {
    s.saveRequested = false;
    if (s.path.empty()) ui::openBrowser(c.ui, BrowseFor::SaveModel, ".");
    else if (Status st = saveModel(s, s.path); !st) s.error = st.error().message;
    else removeAutosaveOf(s.path);
  }
  if (!s.saveAsPath.empty()) {
    const std::string path = s.saveAsPath;
    s.saveAsPath.clear();
    const std::string before = s.path;
    if (Status st = saveModel(s, path); !st) {
      s.error = st.error().message;
    } else {
      removeAutosaveOf(before);
      // A recovered copy, now saved where it belongs, is not offered again.
      if (before.rfind(autosaveFolder(), 0) == 0) removeRecovery({before, "", ""});
      s.settings.addRecent(std::filesystem::absolute(path).lexically_normal().string());
      fileChanged = true;
    }
  }
  return fileChanged;
}

}  // namespace skin::app
