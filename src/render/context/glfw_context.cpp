// A GLFW window with a 3.3 core context: the viewer's backend.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "render/context/backends.h"

namespace skin::render {
namespace {

class GlfwContext final : public Context {
 public:
  explicit GlfwContext(GLFWwindow* w) : window_(w) {}
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }
  const char* backend() const override { return "glfw"; }
  GetProcAddress procAddress() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(glfwGetProcAddress(name)); };
  }
  bool makeCurrent() override {
    glfwMakeContextCurrent(window_);
    return true;
  }
  void swapBuffers() override { glfwSwapBuffers(window_); }
  void* nativeWindow() const override { return window_; }

 private:
  GLFWwindow* window_;
};

}  // namespace

Result<std::unique_ptr<Context>> createGlfwContext(const ContextRequest& request) {
  if (!glfwInit()) {
    const char* why = nullptr;
    glfwGetError(&why);
    return Error{std::string("glfw: cannot initialise (") + (why ? why : "no display?") + ")"};
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);  // macOS needs it; harmless elsewhere
  glfwWindowHint(GLFW_VISIBLE, request.visible ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, request.samples);
  GLFWwindow* w = glfwCreateWindow(request.width, request.height, request.title.c_str(), nullptr, nullptr);
  if (!w) {
    const char* why = nullptr;
    glfwGetError(&why);
    glfwTerminate();
    return Error{std::string("glfw: cannot open a window with OpenGL 3.3 core (") + (why ? why : "unknown") + ")"};
  }
  auto c = std::make_unique<GlfwContext>(w);
  c->makeCurrent();
  return std::unique_ptr<Context>(std::move(c));
}

}  // namespace skin::render
