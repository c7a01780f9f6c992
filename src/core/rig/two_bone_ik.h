#pragma once
// Analytic two-bone IK for a limb: root (shoulder, hip) -> middle (elbow, knee) -> effector (wrist,
// ankle), the effector's parent and grandparent. Where CCD (rig/ik.h) iterates over any chain,
// this places a limb in one step and says where the elbow goes:
//
//   1. the middle joint turns until the root-to-effector distance is the root-to-target distance
//      (the law of cosines), about its hinge axis when it has a hinge limit, else about the axis
//      of the limb's current bend; within the hinge's range only, the nearest reachable distance
//      when the target needs more (too close: folded as far as allowed; beyond reach: straight);
//   2. the root swings the limb so that the effector points at the target, then twists it about
//      the root-target line so that the middle joint lies on the side of the pole (when given; else
//      the limb keeps its current bend plane as closely as a swing can).
//
// Each joint's turn is worked out in its parent's frame (the frame its local rotation turns in),
// not from a decomposition of the world matrices as CCD does: exact under any scale the ancestors
// carry, non-uniform and sheared included. Under the root's own non-uniform scale the bend is no
// law of cosines any more and is solved numerically; the limb's reach then also depends on the
// plane it bends in, which a hinge fixes (without one, the current plane is kept, not searched).
#include <optional>

#include <glm/glm.hpp>

#include "core/model.h"
#include "core/rig/joint_limits.h"
#include "core/rig/pose.h"
#include "core/util/result.h"

namespace skin {

struct TwoBoneOptions {
  // World point the middle joint bends toward (ahead of the knee, behind the elbow); none: the
  // current bend plane.
  std::optional<glm::vec3> pole;
  // The middle joint's limit is honoured (a hinge limit decides the bend axis and its range; a
  // cone limit clamps the result); the root's limit is not (the root must turn freely to aim).
  const JointLimits* limits = nullptr;
};

struct TwoBoneResult {
  int root = -1, middle = -1;  // the nodes that turned
  float distance = 0;          // effector to target after solving
  bool reachable = true;       // the target lies within the limb's reach (and the hinge range's)
  bool limitedByHinge = false; // the middle joint stopped at an end of its hinge range short of the target
};

// Turns the parent and grandparent of `effector` (a node) in `pose` so that the effector reaches
// `target` (world space), or comes as close as the limb and the middle joint's limit allow. An
// error, with the pose untouched, when the effector has no grandparent, a bone of the chain has
// zero length or the chain sits under a zero scale.
Result<TwoBoneResult> solveTwoBone(const Model& model, Pose& pose, int effector, const glm::vec3& target,
                                   const TwoBoneOptions& options = {});

}  // namespace skin
