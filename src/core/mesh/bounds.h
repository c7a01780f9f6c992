#pragma once
// The box around everything the default scene draws at a pose: skinned meshes deformed on the
// CPU, rigid meshes placed by their nodes. What camera framing needs.
#include <glm/glm.hpp>

#include "core/model.h"
#include "core/rig/pose.h"
#include "core/skinning/skin_model.h"

namespace skin {

struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  bool empty() const { return min.x > max.x; }
  void add(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  glm::vec3 center() const { return 0.5f * (min + max); }
  float diagonal() const { return empty() ? 0.0f : glm::length(max - min); }
};

Bounds posedBounds(const Model& model, const Pose& pose, Method method);

}  // namespace skin
