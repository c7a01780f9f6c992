#include "app/window_events.h"

#include <GLFW/glfw3.h>

#include "app/mouse_queue.h"

namespace skin::app::window_events {
namespace {

unsigned g_events = 0;
std::vector<std::string> g_dropped;
bool g_letterDown[26] = {};
MouseQueue g_mouse;
MouseQueue::State g_mouseState;

void onDrop(GLFWwindow*, int count, const char** paths) {
  ++g_events;
  for (int i = 0; i < count; ++i) g_dropped.emplace_back(paths[i]);
}

void onKey(GLFWwindow*, int key, int, int action, int) {
  ++g_events;
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z) g_letterDown[key - GLFW_KEY_A] = action != GLFW_RELEASE;
}

}  // namespace

void install(GLFWwindow* w) {
  glfwSetDropCallback(w, onDrop);
  glfwSetKeyCallback(w, onKey);
  glfwSetCursorPosCallback(w, [](GLFWwindow*, double x, double y) {
    ++g_events;
    g_mouse.move({static_cast<float>(x), static_cast<float>(y)});
  });
  glfwSetMouseButtonCallback(w, [](GLFWwindow* win, int button, int action, int) {
    ++g_events;
    // Where the pointer was when the button changed: GLFW has handled the events before it.
    double x = 0, y = 0;
    glfwGetCursorPos(win, &x, &y);
    g_mouse.button(button, action == GLFW_PRESS, {static_cast<float>(x), static_cast<float>(y)});
  });
  glfwSetScrollCallback(w, [](GLFWwindow*, double, double) { ++g_events; });
  glfwSetCharCallback(w, [](GLFWwindow*, unsigned) { ++g_events; });
  glfwSetWindowFocusCallback(w, [](GLFWwindow*, int) { ++g_events; });
  glfwSetCursorEnterCallback(w, [](GLFWwindow*, int) { ++g_events; });
  glfwSetWindowSizeCallback(w, [](GLFWwindow*, int, int) { ++g_events; });
  glfwSetFramebufferSizeCallback(w, [](GLFWwindow*, int, int) { ++g_events; });
  glfwSetWindowRefreshCallback(w, [](GLFWwindow*) { ++g_events; });
  glfwSetWindowIconifyCallback(w, [](GLFWwindow*, int) { ++g_events; });
  glfwSetWindowMaximizeCallback(w, [](GLFWwindow*, int) { ++g_events; });
  glfwSetWindowContentScaleCallback(w, [](GLFWwindow*, float, float) { ++g_events; });
}

unsigned count() { return g_events; }

void drop(const std::string& path) { g_dropped.push_back(path); }

std::vector<std::string> takeDropped() {
  std::vector<std::string> out;
  out.swap(g_dropped);
  return out;
}

bool nextMouse(float pos[2], bool down[5]) {
  if (!g_mouse.next(g_mouseState)) return false;
  pos[0] = g_mouseState.pos.x;
  pos[1] = g_mouseState.pos.y;
  for (int b = 0; b < MouseQueue::kButtons; ++b) down[b] = g_mouseState.down[b];
  if (g_mouse.pending()) ++g_events;  // the rest at the next frame: draw it
  return true;
}

bool letterDown(int glfwKey) {
  return glfwKey >= GLFW_KEY_A && glfwKey <= GLFW_KEY_Z && g_letterDown[glfwKey - GLFW_KEY_A];
}

}  // namespace skin::app::window_events
