#include "app/window_events.h"

#include <GLFW/glfw3.h>

namespace skin::app::window_events {
namespace {

unsigned g_events = 0;
std::vector<std::string> g_dropped;
bool g_letterDown[26] = {};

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
  glfwSetCursorPosCallback(w, [](GLFWwindow*, double, double) { ++g_events; });
  glfwSetMouseButtonCallback(w, [](GLFWwindow*, int, int, int) { ++g_events; });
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

bool letterDown(int glfwKey) {
  return glfwKey >= GLFW_KEY_A && glfwKey <= GLFW_KEY_Z && g_letterDown[glfwKey - GLFW_KEY_A];
}

}  // namespace skin::app::window_events
