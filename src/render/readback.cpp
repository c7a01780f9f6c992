#include "render/readback.h"

#include "render/gl/gl.h"

namespace skin::render {

RgbaImage readBackBuffer(int w, int h) {
  RgbaImage im(w, h);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, im.pixels.data());
  flipRows(im);  // GL's rows run bottom to top
  for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;
  return im;
}

}  // namespace skin::render
