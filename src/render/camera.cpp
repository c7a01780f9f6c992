#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace skin::render {

glm::vec3 Camera::eye() const {
  const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  glm::vec3 dir(std::sin(yaw) * std::cos(pitch), std::sin(pitch), std::cos(yaw) * std::cos(pitch));
  return target + distance * dir;
}

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovyDegrees), aspect, nearPlane, farPlane);
}

Camera frame(const Bounds& b, float yaw, float pitch, float aspect) {
  Camera c;
  c.yawDegrees = yaw;
  c.pitchDegrees = pitch;
  if (b.empty()) return c;
  c.target = b.center();
  // The nearest distance at which all eight corners of the box fall inside both fields of view,
  // plus a 6% margin: tighter than a bounding sphere for long shapes (a fox, a cylinder).
  const float tanV = std::tan(glm::radians(c.fovyDegrees) * 0.5f), tanH = tanV * aspect;
  c.distance = 1.0f;
  const glm::vec3 toEye = glm::normalize(c.eye() - c.target);
  const glm::vec3 right = glm::normalize(glm::cross(glm::vec3(0, 1, 0), toEye));
  const glm::vec3 up = glm::cross(toEye, right);
  float d = 0;
  for (int k = 0; k < 8; ++k) {
    glm::vec3 corner((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
    glm::vec3 o = corner - c.target;
    float z = glm::dot(o, toEye);
    d = std::max({d, z + std::abs(glm::dot(o, right)) / tanH, z + std::abs(glm::dot(o, up)) / tanV});
  }
  const float radius = std::max(0.5f * b.diagonal(), 1e-6f);
  c.distance = std::max(1.06f * d, 1e-3f);
  c.nearPlane = std::max(c.distance - 2.0f * radius, c.distance * 1e-3f);
  c.farPlane = c.distance + 2.0f * radius;
  return c;
}

}  // namespace skin::render
