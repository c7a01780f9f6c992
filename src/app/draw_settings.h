#pragma once
// What a viewport asks the renderer to draw, from the viewer's state: its method, the weight or
// difference view, the overlays and the look. No GL: tested on its own.
#include "app/panels/panels.h"
#include "app/viewer_state.h"
#include "render/renderer.h"

namespace skin::app {

// `overlayScale`: joint point sizes (the UI scale times the framebuffer's).
// `index`: the viewport's place in the layout; the difference map is drawn in the first only
// (the others draw their methods shaded), so a split view shows it once, beside a method.
render::DrawSettings drawSettingsFor(const ViewerState& s, const ui::ViewportRect& viewport, float overlayScale,
                                     size_t index = 0);

}  // namespace skin::app
