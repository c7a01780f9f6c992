#pragma once
// The camera's bookkeeping each frame, apart from input: a new model is framed from its front,
// a new layout (split, 2x2) keeps the view the user set with the distance its aspect needs, and
// a camera move that ended becomes a step of the camera's own undo history.
#include <cstddef>
#include <vector>

#include "app/viewer_state.h"
#include "app/viewport_rect.h"

namespace skin::app {

struct CameraFraming {
  bool framedOnce = false;  // false: a new model, framed at the next frame
  size_t viewports = 0;     // how many viewports the framing was made for
  float aspect = 1.0f;
};

// After the layout and the shortcuts: follows the layout and frames a new model.
void followLayout(ViewerState& s, CameraFraming& framing, const std::vector<ui::ViewportRect>& viewports);
// After everything that moves the camera this frame (`seconds`: a clock).
void settleCamera(ViewerState& s, bool wheel, double seconds);

}  // namespace skin::app
