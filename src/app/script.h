#pragma once
// A deterministic script of input events and commands for the viewer, so the real window can be
// tested under Xvfb: `skinlab MODEL --script FILE`. One command per line; '#' starts a comment.
//
//   move X Y              pointer to window pixel (X, Y)
//   press [left|middle|right] / release [...]
//   drag BUTTON X0 Y0 X1 Y1 [STEPS]   press at (X0, Y0), move in STEPS, release at (X1, Y1)
//   scroll STEPS          wheel steps (positive: toward the scene)
//   key NAME [ctrl] [shift]   a key press and release: a-z, 0-9, f1-f12, space, enter, escape, delete
//   wait FRAMES           let the viewer run that many frames
//   command NAME [ARG]    a viewer command by name (e.g. `command select Tip`, `command method dqs`)
//   screenshot PATH       the window's pixels as PNG
//   expect NAME VALUE     fail the script unless the viewer's state NAME equals VALUE
//   quit
#include <string>
#include <vector>

#include "core/util/result.h"

namespace skin::app {

enum class Button { Left, Middle, Right };

struct ScriptStep {
  enum class Kind { Move, Press, Release, Drag, Scroll, Key, Wait, Command, Screenshot, Expect, Quit };
  Kind kind = Kind::Wait;
  int line = 0;
  Button button = Button::Left;
  float x = 0, y = 0, x1 = 0, y1 = 0;
  int count = 1;          // drag steps, wait frames, scroll steps
  bool ctrl = false, shift = false;
  std::string name;       // key, command, expected state or screenshot path
  std::string argument;   // command argument or expected value
};

// Parses the whole script; an error names the line ("script.txt:4: drag needs 4 numbers").
Result<std::vector<ScriptStep>> parseScript(const std::string& text, const std::string& file);

}  // namespace skin::app
