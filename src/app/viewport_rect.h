#pragma once
// Where a 3D viewport is in the window and which skinning method it draws.
#include <glm/glm.hpp>

#include "core/skinning/method.h"

namespace skin::app::ui {

// One 3D viewport in window coordinates (pixels from the top left, ImGui's).
struct ViewportRect {
  glm::vec2 pos{0.0f}, size{0.0f};
  Method method = Method::Lbs;
  bool contains(glm::vec2 p) const {
    return p.x >= pos.x && p.y >= pos.y && p.x < pos.x + size.x && p.y < pos.y + size.y;
  }
};

}  // namespace skin::app::ui
