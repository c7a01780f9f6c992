#pragma once
// An OpenGL 3.3 core context behind one small interface; one file per backend (OSMesa, EGL
// surfaceless, GLFW window), chosen by name. Backend headers never leak out of their file.
#include <memory>
#include <string>

#include "core/util/result.h"

namespace skin::render {

using GlProc = void (*)();
using GetProcAddress = GlProc (*)(const char* name);

class Context {
 public:
  virtual ~Context() = default;
  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual const char* backend() const = 0;  // "osmesa", "egl", "glfw"
  virtual GetProcAddress procAddress() const = 0;
  virtual bool makeCurrent() = 0;
  // Window backends present their back buffer; headless ones draw into framebuffers only.
  virtual void swapBuffers() {}
  // The window behind a window backend (a GLFWwindow* for glfw), for the viewer's input and UI;
  // null for headless backends.
  virtual void* nativeWindow() const { return nullptr; }
};

struct ContextRequest {
  std::string backend = "auto";  // auto | osmesa | egl | glfw
  int width = 64, height = 64;   // the window (glfw) or the default surface; offscreen targets are separate
  std::string title = "skinlab";
  bool visible = true;           // glfw only
  int samples = 0;               // glfw only: multisampling of the window's own framebuffer
};

// Creates the context, makes it current, loads the GL entry points and checks for 3.3 core.
// `auto` tries egl, then osmesa; the result names the backend it picked.
Result<std::unique_ptr<Context>> createContext(const ContextRequest& request);

// "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 core" of the current context.
std::string describeCurrentContext();

}  // namespace skin::render
