#pragma once
// The viewer's small settings file in the user's config folder ($XDG_CONFIG_HOME/skinlab, else
// ~/.config/skinlab): window size and the recent files. Saved atomically; a damaged file is
// reported and replaced by defaults, never fatal.
#include <string>
#include <vector>

#include "core/util/result.h"

namespace skin::app {

struct Settings {
  int windowWidth = 1280, windowHeight = 800;
  std::vector<std::string> recentFiles;  // most recent first, at most kMaxRecent
  float leftPanelWidth = 250, rightPanelWidth = 330;  // the viewer's side panels, before UI scale

  static constexpr size_t kMaxRecent = 10;
  // Moves `path` to the front (adding it when new) and trims the list.
  void addRecent(const std::string& path);
};

// The folder for skinlab's config files, from the environment.
std::string configFolder();

Status saveSettings(const Settings& s, const std::string& path);
// Missing file: defaults, no warning. Unreadable or malformed: defaults and a warning.
Settings loadSettings(const std::string& path, Warnings& warnings);
// The same from the file's text; `where` begins every warning (the path). For loadSettings and the fuzzer.
Settings settingsFromJson(const std::string& text, const std::string& where, Warnings& warnings);

}  // namespace skin::app
