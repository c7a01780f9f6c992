#pragma once
// What the viewer's window told it between frames: a count of every input and window event
// (the viewer draws only after one, or while something moves on its own), the files dropped on
// it, and the letter keys held at their physical places. Install before ImGui's GLFW backend,
// which then chains to these callbacks.
#include <string>
#include <vector>

struct GLFWwindow;

namespace skin::app::window_events {

void install(GLFWwindow* window);
// Events since start-up (compare with an earlier value: wraps harmlessly).
unsigned count();
// A file to open at the next frame, as if dropped on the window.
void drop(const std::string& path);
// The files dropped since the last call, oldest first.
std::vector<std::string> takeDropped();
// Letter keys as pressed at their physical places (GLFW's codes follow the US layout); the frame
// loop hands them to ImGui as the letters the user's layout prints on them, so Ctrl+Z is Z on a
// QWERTZ or AZERTY keyboard too. `glfwKey` in GLFW_KEY_A..GLFW_KEY_Z.
bool letterDown(int glfwKey);
// The pointer for this frame from the queued mouse events (app/mouse_queue.h): true when any
// were queued, with `pos` (window coordinates) and `down` (buttons 0-4) as of the first button
// change among them. Events left for later frames keep the viewer drawing.
bool nextMouse(float pos[2], bool down[5]);

}  // namespace skin::app::window_events
