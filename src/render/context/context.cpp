#include "render/context/context.h"

#include "render/context/backends.h"
#include "render/gl/gl.h"

namespace skin::render {
namespace {

// Loads the entry points through the context's own lookup, so the same binary draws into a
// window or headless, and checks that what it got is 3.3 core or later.
Status loadGl(Context& c) {
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(c.procAddress())))
    return Error{std::string(c.backend()) + ": could not load the OpenGL entry points"};
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major < 3 || (major == 3 && minor < 3))
    return Error{std::string(c.backend()) + ": OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                 ", skinlab needs 3.3 core"};
  return Ok{};
}

Result<std::unique_ptr<Context>> tryBackend(const std::string& name, const ContextRequest& r) {
  Result<std::unique_ptr<Context>> c = name == "osmesa" ? createOsmesaContext(r)
                                       : name == "egl"  ? createEglContext(r)
                                                        : createGlfwContext(r);
  if (!c) return c;
  if (Status s = loadGl(**c); !s) return s.error();
  return c;
}

}  // namespace

Result<std::unique_ptr<Context>> createContext(const ContextRequest& request) {
  const std::string& b = request.backend;
  if (b == "osmesa" || b == "egl" || b == "glfw") return tryBackend(b, request);
  if (b != "auto") return Error{"unknown backend '" + b + "' (expected auto, osmesa, egl or glfw)"};
  std::string tried;
  for (const char* name : {"egl", "osmesa"}) {
    auto c = tryBackend(name, request);
    if (c) return c;
    tried += (tried.empty() ? "" : "; ") + c.error().message;
  }
  return Error{"no OpenGL 3.3 context available: " + tried};
}

std::string describeCurrentContext() {
  auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", OpenGL " + str(GL_VERSION);
}

}  // namespace skin::render
