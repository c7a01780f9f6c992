#pragma once
// Inverse kinematics for dragging a joint as an end effector: cyclic coordinate descent (CCD)
// over the chain of `chainLength` ancestors, rotating each joint's local rotation so the end
// effector approaches the target. Plain data in and out: the viewer's IK drag calls this.
// With joint limits, each joint is clamped to its limit after each of its updates, and a hinge
// joint's step is the best turn about its hinge axis (effector and target directions projected
// onto the plane it moves in) rather than a free turn whose sideways part the clamp then drops.
#include <glm/glm.hpp>

#include "core/model.h"
#include "core/rig/joint_limits.h"
#include "core/rig/pose.h"

namespace skin {

struct IkOptions {
  int chainLength = 2;      // joints above the effector that may rotate (elbow, shoulder: 2)
  int iterations = 32;
  float tolerance = 1e-4f;  // stop when the effector is this close (model units)
  // Limits the chain's joints must stay within (not owned; nullptr: every joint is free). Chain
  // joints that start outside their limit are clamped first.
  const JointLimits* limits = nullptr;
};

struct IkResult {
  float distance = 0;  // effector to target after solving
  int iterations = 0;
  int chainUsed = 0;   // may be shorter than asked when the hierarchy ends
};

// Moves `effector` (a node) toward `target` (world space) by rotating its ancestors in `pose`.
IkResult solveCcd(const Model& model, Pose& pose, int effector, const glm::vec3& target, const IkOptions& options = {});

}  // namespace skin
