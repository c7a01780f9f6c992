#include "app/keymap.h"

#include "app/key_codes.h"

namespace skin::app {

const std::vector<KeyBinding>& keyBindings() {
  using keys::letter;
  static const std::vector<KeyBinding> table = {
      {letter('z'), true, false, "undo", "", "Ctrl+Z", "undo"},
      {letter('z'), true, true, "redo", "", "Ctrl+Shift+Z", "redo"},
      {letter('y'), true, false, "redo", "", "Ctrl+Y", "redo"},
      {letter('z'), true, false, "camera-undo", "", "Ctrl+Alt+Z", "undo a camera move (apart from edits)", true},
      {letter('z'), true, true, "camera-redo", "", "Ctrl+Alt+Shift+Z", "redo a camera move", true},
      {letter('o'), true, false, "browse", "open", "Ctrl+O", "open a model (or drop a file on the window)"},
      {letter('s'), true, false, "save", "", "Ctrl+S", "save the model with its weights"},
      {letter('q'), true, false, "quit", "", "Ctrl+Q", "quit (asks about unsaved edits)"},
      {letter('f'), false, false, "frame", "", "F", "frame the selection (vertices in paint mode, else the joint), or the model"},
      {keys::kHome, false, false, "front", "", "Home", "view the model from its front, all of it"},
      {'1', false, false, "view", "front", "1", "front view (Blender's numpad layout, on the number row)"},
      {'1', true, false, "view", "back", "Ctrl+1", "back view"},
      {'3', false, false, "view", "right", "3", "right side view"},
      {'3', true, false, "view", "left", "Ctrl+3", "left side view"},
      {'7', false, false, "view", "top", "7", "top view"},
      {'7', true, false, "view", "bottom", "Ctrl+7", "bottom view"},
      {letter('r'), false, false, "tool", "rotate", "R", "the Rotate tool"},
      {letter('g'), false, false, "tool", "translate", "G", "the Move tool (grab, as in Blender)"},
      {letter('e'), false, false, "tool", "scale", "E", "the Scale tool (S is the split view)"},
      {letter('i'), false, false, "tool", "ik", "I", "the IK tool"},
      {letter('l'), false, false, "gizmo-space", "", "L", "gizmo axes: the joint's own (local) or the world's"},
      {letter('s'), false, false, "split", "", "S", "split view (two methods side by side)"},
      {letter('d'), false, false, "difference", "", "D", "difference view between two methods"},
      {letter('k'), false, false, "key", "", "K", "key the selected joint's ticked channels at the key time"},
      {letter('k'), false, true, "key", "all", "Shift+K", "key every joint at the key time"},
      {letter('w'), false, false, "paint", "", "W", "weight paint mode: left drag paints, right drag orbits"},
      {letter('b'), false, false, "select-tool", "", "B", "paint mode: the Select tool (click, box, Alt+drag lasso)"},
      {keys::kSpace, false, false, "toggle-play", "", "Space", "play / pause"},
  };
  return table;
}

}  // namespace skin::app
