#pragma once
// Dear ImGui for the viewer's window: its context, the layout file, the font and sizes scaled
// for the monitor (HiDPI), the dark style, and the GLFW and OpenGL 3 backends built from the
// sources Debian's package ships.
struct GLFWwindow;

namespace skin::app {

// `requestedScale` > 0 overrides the monitor's content scale; the result is clamped to [1, 4].
// `iniPath`: where ImGui keeps the window layout (ImGui keeps the pointer: it must outlive
// ImGui); null: nowhere, as scripted runs want (they start from the defaults). Returns the UI
// scale in use.
float setUpImGui(GLFWwindow* window, float requestedScale, const char* iniPath);
void shutDownImGui();

}  // namespace skin::app
