#pragma once
// Which way a model faces, so that the viewer's default camera looks at its front. glTF has no
// rule for it; the conventions are VRM 0.x: the avatar looks toward -Z, VRM 1.0: toward +Z (as
// glTF's own sample characters mostly do). For a humanoid the bones say it themselves: a figure
// whose left side lies at `left` and right side at `right`, with `up` up, faces
// (left - right) x up (a figure facing +Z with +Y up has its left hand at +X).
#include <optional>

#include <glm/glm.hpp>

#include "core/avatar.h"
#include "core/model.h"

namespace skin {

enum class FacingSource { Convention, HumanoidBones };

struct FacingInput {
  VrmVersion vrm = VrmVersion::None;
  // World rest positions of a left/right pair of humanoid bones (upper legs, else upper arms,
  // else shoulders), when the avatar maps them.
  std::optional<glm::vec3> left, right;
  glm::vec3 up{0, 1, 0};
};

struct Facing {
  glm::vec3 front{0, 0, 1};  // unit, perpendicular to `up`
  FacingSource source = FacingSource::Convention;
};

// Pure: the bones when they give a direction (the pair not on the up axis), else the VRM
// version's convention; a model that is no VRM faces +Z.
Facing facingOf(const FacingInput& in);

// The input for `model`: its avatar's version and bones at the rest pose.
FacingInput facingInputOf(const Model& model);

// The orbit yaw (degrees about +Y, 0 = the camera on +Z looking toward -Z) whose camera sits in
// front of a model facing `front`.
float frontYawDegrees(const glm::vec3& front);

}  // namespace skin
