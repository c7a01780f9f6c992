#pragma once
// What the IK tools need besides the pose: each joint's limit and each limb's pole. Plain data,
// saved with the pose (rig/pose_file.h).
#include <map>

#include <glm/glm.hpp>

#include "core/rig/joint_limits.h"

namespace skin {

struct IkSetup {
  JointLimits limits;
  // Pole points by effector node (the joint a two-bone drag moves: a wrist, an ankle), world
  // space: where its chain's middle joint bends toward (rig/two_bone_ik.h).
  std::map<int, glm::vec3> poles;
};

}  // namespace skin
