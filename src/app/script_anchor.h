#pragma once
// Where a script's `@NAME` position is (window pixels): `@ui:WIDGET` a widget drawn last frame,
// `@gizmo:HANDLE` a handle of the selected joint's gizmo (or `@gizmo:pole`, its pole target),
// `@at:X,Y,Z` a world point, else a joint by name; all in the first viewport. nullopt when it is not on screen.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "app/ui_state.h"
#include "app/viewer_state.h"
#include "app/viewport_rect.h"

namespace skin::app {

std::optional<glm::vec2> scriptAnchor(const ViewerState& s, const UiState& ui, const std::vector<ui::ViewportRect>& viewports,
                                      const std::string& name);

}  // namespace skin::app
