#pragma once
// The selected joint's gizmos as shapes in window pixels, free of GL and ImGui: where each
// handle is drawn and which handle the cursor is on. The overlay draws exactly these shapes
// and the viewport input hit-tests them, so what is seen is what is grabbed; scripts find a
// handle by name (gizmoAnchor) rather than by pixel.
//
//   rotate     a view-axis ring around a trackball disc (as before), and one ring per axis of
//              the gizmo's frame (X red, Y green, Z blue), their far halves dimmed
//   translate  an arrow per axis, a square per plane (between its two axes), a free-move disc
//   scale      a line with a box per axis, a uniform-scale disc in the middle
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "render/camera.h"

namespace skin::app {

enum class GizmoTool { Rotate, Translate, Scale };
// The frame the axis handles follow: the joint's own axes, or the world's.
enum class GizmoSpace { Local, World };
const char* gizmoSpaceName(GizmoSpace s);

enum class GizmoPart {
  None,
  ViewRing, Trackball,         // rotate
  RingX, RingY, RingZ,         // rotate about one axis
  ArrowX, ArrowY, ArrowZ,      // translate along one axis
  PlaneYZ, PlaneXZ, PlaneXY,   // translate in a plane (named by its two axes; index = its normal)
  Free,                        // translate in the view plane
  ScaleX, ScaleY, ScaleZ,      // scale along one axis (always the joint's own)
  ScaleUniform,
};
// "ring-x", "arrow-y", "plane-xy", "scale", ...: the names scripts use (@gizmo:NAME).
const char* gizmoPartName(GizmoPart p);
std::optional<GizmoPart> gizmoPartNamed(const std::string& name);
// The axis (0, 1, 2) an axis, ring, plane (its normal) or scale handle is about; -1 for the rest.
int gizmoAxis(GizmoPart p);

// Sizes in pixels before the UI scale.
struct GizmoStyle {
  float radius = 70;          // the view ring, the axis rings, the arrows' length
  float ringHalfWidth = 9;    // how far from a ring a press still grabs it
  float handle = 7;           // half the size of arrow tips, plane squares, scale boxes
  float centre = 12;          // the free-move / uniform-scale disc
};

struct GizmoShape {
  GizmoTool tool = GizmoTool::Rotate;
  float scale = 1;                // the UI scale the pixel sizes were multiplied by
  GizmoStyle style;
  glm::vec2 centre{0.0f};         // the joint, window pixels
  std::array<glm::vec3, 3> axes;  // unit world directions of the frame's X, Y, Z
  // Rotate: each axis ring as a closed polyline, and per point whether it faces the viewer.
  std::array<std::vector<glm::vec2>, 3> rings;
  std::array<std::vector<char>, 3> ringFront;
  // Translate and scale: each axis handle's end, window pixels; false when the axis points
  // (almost) along the line of sight, where dragging along it means nothing.
  std::array<glm::vec2, 3> axisEnd;
  std::array<bool, 3> axisShown{};
  // Translate: each plane's square (corners in order), shown while the plane faces the viewer.
  std::array<std::array<glm::vec2, 4>, 3> plane;
  std::array<bool, 3> planeShown{};
};

// The shape for a joint at world `position` whose frame is `frame` (the joint's world rotation
// for Local; identity for World), seen by `camera` in a viewport at `viewportPos` of `size`.
GizmoShape gizmoShape(GizmoTool tool, const render::Camera& camera, glm::vec2 viewportPos, glm::vec2 size,
                      const glm::vec3& position, const glm::quat& frame, float uiScale, GizmoStyle style = {});

// The handle under `cursor` (window pixels), the nearest when several are close.
GizmoPart gizmoPartAt(const GizmoShape& shape, glm::vec2 cursor);
// Where a handle is grabbed (window pixels): the point a script presses for @gizmo:NAME.
std::optional<glm::vec2> gizmoAnchor(const GizmoShape& shape, GizmoPart part);

}  // namespace skin::app
