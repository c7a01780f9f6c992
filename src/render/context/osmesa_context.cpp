// OSMesa: Mesa's off-screen software renderer (llvmpipe). Debian 12 ships it; Mesa 25.1 removed
// it, which is why EGL surfaceless exists beside it.
#include <GL/osmesa.h>

#include <vector>

#include "render/context/backends.h"

namespace skin::render {
namespace {

class OsmesaContext final : public Context {
 public:
  OsmesaContext(OSMesaContext ctx, int w, int h) : ctx_(ctx), w_(w), h_(h), pixels_(size_t(w) * h * 4) {}
  ~OsmesaContext() override { OSMesaDestroyContext(ctx_); }
  const char* backend() const override { return "osmesa"; }
  GetProcAddress procAddress() const override {
    return [](const char* name) -> GlProc { return reinterpret_cast<GlProc>(OSMesaGetProcAddress(name)); };
  }
  bool makeCurrent() override {
    // The default surface only has to exist; skinlab renders into its own framebuffers.
    return OSMesaMakeCurrent(ctx_, pixels_.data(), GL_UNSIGNED_BYTE, w_, h_) == GL_TRUE;
  }

 private:
  OSMesaContext ctx_;
  int w_, h_;
  std::vector<unsigned char> pixels_;
};

}  // namespace

Result<std::unique_ptr<Context>> createOsmesaContext(const ContextRequest& request) {
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx) return Error{"osmesa: could not create an OpenGL 3.3 core context"};
  auto c = std::make_unique<OsmesaContext>(ctx, std::max(1, request.width), std::max(1, request.height));
  if (!c->makeCurrent()) return Error{"osmesa: could not make the context current"};
  return std::unique_ptr<Context>(std::move(c));
}

}  // namespace skin::render
