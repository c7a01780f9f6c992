#include "app/script_anchor.h"

#include <algorithm>
#include <cstdio>

#include "app/ik_poles.h"
#include "app/joint_picking.h"
#include "app/viewport_input.h"

namespace skin::app {

std::optional<glm::vec2> scriptAnchor(const ViewerState& s, const UiState& ui, const std::vector<ui::ViewportRect>& viewports,
                                      const std::string& name) {
  if (name.rfind("ui:", 0) == 0) {
    auto it = ui.widgets.find(name.substr(3));
    if (it == ui.widgets.end()) return std::nullopt;
    return it->second;
  }
  if (viewports.empty()) return std::nullopt;
  if (name.rfind("at:", 0) == 0) {
    // A world point, "at:X,Y,Z".
    glm::vec3 p;
    if (std::sscanf(name.c_str() + 3, "%f,%f,%f", &p.x, &p.y, &p.z) != 3) return std::nullopt;
    const ui::ViewportRect& v = viewports[0];
    const glm::mat4 vp = s.camera.camera().projection(v.size.x / std::max(v.size.y, 1.0f)) * s.camera.camera().view();
    auto projected = projectJoints({0}, {p}, vp, v.size);
    if (!projected[0].visible) return std::nullopt;
    return v.pos + projected[0].pixel;
  }
  if (name == "gizmo:pole") return selectedPolePixel(s, viewports[0]);
  if (name.rfind("gizmo:", 0) == 0) {
    const auto part = gizmoPartNamed(name.substr(6));
    const auto shape = selectedGizmo(s, viewports[0]);
    if (!part || !shape) return std::nullopt;
    return gizmoAnchor(*shape, *part);
  }
  const int node = findNode(s, name);
  if (node < 0) return std::nullopt;
  return jointWindowPixel(s, viewports[0], node);
}

}  // namespace skin::app
