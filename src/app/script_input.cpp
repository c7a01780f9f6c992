#include "app/script_input.h"

#include <imgui.h>

namespace skin::app {

void feedImGui(const VirtualInput& in) {
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(in.mouse.x, in.mouse.y);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = in.buttons[b];
  io.MouseWheel = in.wheel;
  for (bool& k : io.KeysDown) k = false;
  for (int k : in.keys)
    if (k >= 0 && k < static_cast<int>(IM_ARRAYSIZE(io.KeysDown))) io.KeysDown[k] = true;
  io.KeyCtrl = in.ctrl;
  io.KeyShift = in.shift;
  io.KeyAlt = in.alt;
  io.KeySuper = false;
  if (!in.text.empty()) io.AddInputCharactersUTF8(in.text.c_str());
}

}  // namespace skin::app
