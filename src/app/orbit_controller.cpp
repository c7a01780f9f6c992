#include "app/orbit_controller.h"

#include <algorithm>
#include <cmath>

namespace skin::app {

void OrbitController::orbit(glm::vec2 px, std::optional<float> ground) {
  constexpr float kDegreesPerPixel = 0.4f;
  camera_.yawDegrees -= px.x * kDegreesPerPixel;
  const float before = camera_.pitchDegrees;
  float pitch = std::clamp(before + px.y * kDegreesPerPixel, -89.0f, 89.0f);
  if (ground && pitch < before && camera_.distance > 0) {
    // The eye's height is target.y + distance * sin(pitch): the lowest pitch that keeps it on
    // or above the ground, a hair above so the grid is not seen edge on.
    const float margin = 1e-3f * camera_.distance;
    const float lowest = glm::degrees(std::asin(std::clamp((*ground + margin - camera_.target.y) / camera_.distance, -1.0f, 1.0f)));
    pitch = std::max(pitch, std::min(before, lowest));
  }
  camera_.pitchDegrees = pitch;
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

void OrbitController::zoomToward(float steps, glm::vec2 cursor, glm::vec2 viewport) {
  const float factor = std::pow(0.88f, steps);
  // The cursor's ray, met with the plane through the target facing the camera.
  const glm::vec3 eye = camera_.eye();
  const glm::vec3 forward = glm::normalize(camera_.target - eye);
  const float aspect = viewport.x / std::max(viewport.y, 1.0f);
  const glm::vec2 ndc(2.0f * cursor.x / std::max(viewport.x, 1.0f) - 1.0f, 1.0f - 2.0f * cursor.y / std::max(viewport.y, 1.0f));
  const glm::mat4 inverse = glm::inverse(camera_.projection(aspect) * camera_.view());
  glm::vec4 far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 direction = glm::normalize(glm::vec3(far) / far.w - eye);
  const float along = glm::dot(direction, forward);
  glm::vec3 point = camera_.target;
  if (along > 1e-4f) point = eye + direction * (glm::dot(camera_.target - eye, forward) / along);
  const float distance = std::max(camera_.distance * factor, 1e-4f);
  // Eye and target scale about the point (by what the distance did), so its ray is unchanged.
  camera_.target = point + (camera_.target - point) * (distance / camera_.distance);
  camera_.distance = distance;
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
