#include "core/rig/facing.h"

#include <algorithm>
#include <cmath>

#include "core/rig/pose.h"

namespace skin {

Facing facingOf(const FacingInput& in) {
  Facing f;
  const float upLength = glm::length(in.up);
  const glm::vec3 up = upLength > 0 && std::isfinite(upLength) ? in.up / upLength : glm::vec3(0, 1, 0);
  if (in.left && in.right) {
    const glm::vec3 side = *in.left - *in.right;
    const glm::vec3 front = glm::cross(side, up);
    const float l = glm::length(front);
    // A pair one above the other (or at one point) says nothing about the front.
    if (std::isfinite(l) && l > 1e-4f * std::max(glm::length(side), 1e-20f) && l > 0) {
      f.front = front / l;
      f.source = FacingSource::HumanoidBones;
      return f;
    }
  }
  // The conventions, about the up axis: -Z for VRM 0.x, +Z otherwise (when up is +Y).
  glm::vec3 z(0, 0, in.vrm == VrmVersion::V0 ? -1.0f : 1.0f);
  glm::vec3 flat = z - glm::dot(z, up) * up;
  f.front = glm::length(flat) > 1e-6f ? glm::normalize(flat) : glm::vec3(0, 0, 1);
  return f;
}

FacingInput facingInputOf(const Model& model) {
  FacingInput in;
  in.vrm = model.avatar.version;
  if (!model.avatar.isVrm()) return in;
  const auto world = worldTransforms(model, restPose(model));
  for (const char* part : {"UpperLeg", "UpperArm", "Shoulder"}) {
    const int l = model.avatar.nodeOf(std::string("left") + part), r = model.avatar.nodeOf(std::string("right") + part);
    if (l < 0 || r < 0 || l >= static_cast<int>(world.size()) || r >= static_cast<int>(world.size())) continue;
    in.left = glm::vec3(world[l][3]);
    in.right = glm::vec3(world[r][3]);
    if (glm::length(*in.left - *in.right) > 0) break;
  }
  return in;
}

float frontYawDegrees(const glm::vec3& front) {
  // render::Camera puts the eye at target + d (sin yaw, ., cos yaw): in front when that is `front`.
  return glm::degrees(std::atan2(front.x, front.z));
}

}  // namespace skin
