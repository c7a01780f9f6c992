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
  // > 0: once start-up settles, sit idle this many seconds, print the process's CPU use over
  // them ("idle cpu: X% of one core over S s") and quit (the idle-CPU test under Xvfb).
  double measureIdle = 0;
};

// Runs until the window closes (or the script ends); the process exit code.
int runViewer(const ViewerOptions& options);

}  // namespace skin::app
