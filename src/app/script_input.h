#pragma once
// A script's input in place of the devices: what the script says this frame is all ImGui sees
// (the mouse, its buttons and wheel, the keys held, the modifiers, the text typed).
#include "app/script_runner.h"

namespace skin::app {

// Call between the backends' NewFrame and ImGui::NewFrame.
void feedImGui(const VirtualInput& in);

}  // namespace skin::app
