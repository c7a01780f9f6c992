#include "app/file_requests.h"

#include <filesystem>

#include "app/autosave.h"
#include "app/panels/panels.h"

namespace skin::app {

void saveDocument(ViewerState& s, UiState& ui) {
  if (s.path.empty()) ui::openBrowser(ui, BrowseFor::SaveModel, ".");
  else if (Status st = saveModel(s, s.path); !st) s.error = st.error().message;
  else removeAutosaveOf(s.path);
}

void saveDocumentAs(ViewerState& s, const std::string& path) {
  const std::string before = s.path;
  if (Status st = saveModel(s, path); !st) {
    s.error = st.error().message;
    return;
  }
  removeAutosaveOf(before);
  // A recovered copy, now saved where it belongs, is not offered again.
  if (before.rfind(autosaveFolder(), 0) == 0) removeRecovery({before, "", ""});
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(path, ec);
  s.settings.addRecent(ec ? path : absolute.lexically_normal().string());
}

}  // namespace skin::app
