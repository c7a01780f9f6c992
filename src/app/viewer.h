#pragma once
// The interactive viewer: a GLFW window with the ImGui panels over GPU-skinned viewports.
// `skinlab [MODEL] [--script FILE]`; without a model it opens the built-in candy-wrapper rig.
#include <string>

namespace skin::app {

struct ViewerOptions {
  std::string model;       // empty: the built-in candy-wrapper rig
  std::string script;      // run this script of events, then quit (exit 1 when it fails)
  int width = 0, height = 0;  // 0: the size saved in the settings
  bool reportFrameTimes = false;  // print frame-time figures at exit
  float uiScale = 0;              // 0: the monitor's content scale (HiDPI); else this factor
};

// Runs until the window closes (or the script ends); the process exit code.
int runViewer(const ViewerOptions& options);

}  // namespace skin::app
