#include "app/orbit_controller.h"

#include <algorithm>
#include <cmath>

namespace skin::app {

void OrbitController::orbit(glm::vec2 px) {
  constexpr float kDegreesPerPixel = 0.4f;
  camera_.yawDegrees -= px.x * kDegreesPerPixel;
  camera_.pitchDegrees = std::clamp(camera_.pitchDegrees + px.y * kDegreesPerPixel, -89.0f, 89.0f);
}

void OrbitController::pan(glm::vec2 px, glm::vec2 viewport) {
  // World units per pixel at the target's depth, so the grabbed point stays under the cursor.
  const float perPixel =
      2.0f * camera_.distance * std::tan(glm::radians(camera_.fovyDegrees) * 0.5f) / std::max(viewport.y, 1.0f);
  const glm::vec3 toEye = glm::normalize(camera_.eye() - camera_.target);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), toEye));
  const glm::vec3 up = glm::cross(toEye, right);
  camera_.target += (-px.x * right + px.y * up) * perPixel;
}

void OrbitController::zoom(float steps) {
  camera_.distance = std::max(camera_.distance * std::pow(0.88f, steps), 1e-4f);
  // Keep the depth range around the target as it moves.
  camera_.nearPlane = camera_.distance * 1e-3f;
  camera_.farPlane = std::max(camera_.farPlane, camera_.distance * 10.0f);
}

void OrbitController::keepFraming(const Bounds& bounds, float oldAspect, float newAspect) {
  if (bounds.empty() || oldAspect <= 0 || newAspect <= 0 || oldAspect == newAspect) return;
  const float before = render::frame(bounds, camera_.yawDegrees, camera_.pitchDegrees, oldAspect).distance;
  const float after = render::frame(bounds, camera_.yawDegrees, camera_.pitchDegrees, newAspect).distance;
  if (before <= 0) return;
  camera_.distance = std::max(camera_.distance * after / before, 1e-4f);
  camera_.nearPlane = std::min(camera_.nearPlane, camera_.distance * 1e-3f);
  camera_.farPlane = std::max(camera_.farPlane, camera_.distance + 2.0f * bounds.diagonal());
}

void OrbitController::frame(const Bounds& bounds, float aspect) {
  camera_ = render::frame(bounds, camera_.yawDegrees, camera_.pitchDegrees, aspect);
}

}  // namespace skin::app
