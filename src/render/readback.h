#pragma once
// Reading what was drawn back from the window's framebuffer (the viewer's screenshots).
#include "render/image.h"

namespace skin::render {

// The back buffer of the current context, w x h, rows top to bottom, opaque.
RgbaImage readBackBuffer(int width, int height);

}  // namespace skin::render
