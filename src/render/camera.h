#pragma once
// An orbit camera: yaw and pitch about a target at a distance, looking with a vertical field
// of view. Framing puts a box fully in view with a margin.
#include <glm/glm.hpp>

#include "core/mesh/bounds.h"

namespace skin::render {

struct Camera {
  glm::vec3 target{0.0f};
  float yawDegrees = 30.0f;     // about +y, 0 looks along -z (from +z)
  float pitchDegrees = 15.0f;   // positive looks down on the model
  float distance = 3.0f;
  float fovyDegrees = 35.0f;
  float nearPlane = 0.01f, farPlane = 100.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

// A camera at the given angles that frames `bounds` (its bounding sphere) for the aspect ratio.
Camera frame(const Bounds& bounds, float yawDegrees, float pitchDegrees, float aspect);

}  // namespace skin::render
