#pragma once
// The viewer's keyboard shortcuts: one table of keys to named actions (actions.h), which the
// shortcut handler runs and the help window lists.
#include <string>
#include <vector>

namespace skin::app {

struct KeyBinding {
  int key;             // a key code (key_codes.h)
  bool ctrl, shift;    // the modifiers held, exactly
  std::string action;  // the action's name
  std::string argument;
  std::string keys;    // as the help shows it: "Ctrl+Shift+Z"
  std::string help;
  bool alt = false;    // with Ctrl: Alt held too, exactly (Ctrl+Alt+Z); letters alone ignore it
};

const std::vector<KeyBinding>& keyBindings();

}  // namespace skin::app
