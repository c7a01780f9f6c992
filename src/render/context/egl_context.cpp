// EGL without a window: the surfaceless platform (Mesa) or, failing that, the first EGL device
// (GPU drivers). The future-proof headless path now that Mesa 25.1 has dropped OSMesa.
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "render/context/backends.h"

namespace skin::render {
namespace {

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay d, EGLContext c) : display_(d), ctx_(c) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, ctx_);
    eglTerminate(display_);
  }
  const char* backend() const override { return "egl"; }
  GetProcAddress procAddress() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(eglGetProcAddress(name)); };
  }
  bool makeCurrent() override { return eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_) == EGL_TRUE; }

 private:
  EGLDisplay display_;
  EGLContext ctx_;
};

std::string eglError(const char* what) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "egl: %s failed (error 0x%04x)", what, eglGetError());
  return buf;
}

EGLDisplay openDisplay() {
  auto getPlatformDisplay =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!getPlatformDisplay) return EGL_NO_DISPLAY;
  EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  EGLDeviceEXT device;
  EGLint count = 0;
  if (queryDevices && queryDevices(1, &device, &count) && count > 0) {
    d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  }
  return EGL_NO_DISPLAY;
}

}  // namespace

Result<std::unique_ptr<Context>> createEglContext(const ContextRequest&) {
  EGLDisplay d = openDisplay();
  if (d == EGL_NO_DISPLAY) return Error{"egl: no surfaceless or device display"};
  if (!eglBindAPI(EGL_OPENGL_API)) return Error{eglError("eglBindAPI(OpenGL)")};
  // No surface is ever made (skinlab draws into framebuffers), but configs must name a surface
  // type: pbuffer is what the surfaceless and device platforms offer.
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config;
  EGLint n = 0;
  if (!eglChooseConfig(d, configAttribs, &config, 1, &n) || n == 0) {
    std::string e = n == 0 ? "egl: no config offers desktop OpenGL" : eglError("eglChooseConfig");
    eglTerminate(d);
    return Error{e};
  }
  const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext ctx = eglCreateContext(d, config, EGL_NO_CONTEXT, ctxAttribs);
  if (ctx == EGL_NO_CONTEXT) {
    std::string e = eglError("eglCreateContext(3.3 core)");
    eglTerminate(d);
    return Error{e};
  }
  auto c = std::make_unique<EglContext>(d, ctx);
  if (!c->makeCurrent()) return Error{eglError("eglMakeCurrent")};
  return std::unique_ptr<Context>(std::move(c));
}

}  // namespace skin::render
