#pragma once
// What a viewport asks the renderer to draw, from the viewer's state: its method, the weight or
// difference view, the overlays and the look. No GL: tested on its own.
#include "app/panels/panels.h"
#include "app/viewer_state.h"
#include "render/renderer.h"

namespace skin::app {

// `overlayScale`: joint point sizes (the UI scale times the framebuffer's).
render::DrawSettings drawSettingsFor(const ViewerState& s, const ui::ViewportRect& viewport, float overlayScale);

}  // namespace skin::app
