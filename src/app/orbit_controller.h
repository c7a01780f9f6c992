#pragma once
// The viewport camera as a technical artist expects it (Blender / the Khronos sample viewer):
// left drag orbits, middle drag or shift+left drag pans, the wheel zooms toward the point under
// the cursor, F frames the model or a point; the orbit stops at the ground unless asked not to.
// Input in pixels; the camera is the render layer's.
#include <optional>

#include <glm/glm.hpp>

#include "core/mesh/bounds.h"
#include "render/camera.h"

namespace skin::app {

class OrbitController {
 public:
  render::Camera& camera() { return camera_; }
  const render::Camera& camera() const { return camera_; }

  // Degrees per pixel of drag; pitch stays within +-89 so the view never flips. With a `ground`
  // height the eye does not go below it (a camera already below may only come up).
  void orbit(glm::vec2 pixels, std::optional<float> ground = std::nullopt);
  // Moves the target in the view plane so the point under the cursor follows it.
  void pan(glm::vec2 pixels, glm::vec2 viewport);
  // Wheel steps: each step moves 12% closer (positive) or farther (negative), toward the target.
  void zoom(float steps);
  // The same toward the point under `cursor` (pixels in a viewport of `viewport`) at the
  // target's depth, which stays under the cursor: the whole view scales about it.
  void zoomToward(float steps, glm::vec2 cursor, glm::vec2 viewport);
  // Frames a box at the current angles (F), for the viewport's aspect.
  void frame(const Bounds& bounds, float aspect);
  // The viewport's shape changed (a split, a 2x2 grid): keeps the view the user set (angles,
  // target, zoom) and scales the distance by what framing `bounds` needs at the new aspect
  // against the old, so what fitted still fits and a zoom stays a zoom.
  void keepFraming(const Bounds& bounds, float oldAspect, float newAspect);

 private:
  render::Camera camera_;
};

}  // namespace skin::app
