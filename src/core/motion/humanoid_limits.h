#pragma once
// Joint limits for the humanoid bones a rig has (core/motion/humanoid.h finds them by name and
// structure in Mixamo, Blender, VRM, CMU... rigs; a limb it does not place, by names alone):
// elbows and knees as hinges whose axes come from
// the rest pose (core/rig/limb_limits.h), and, when asked, generous cones for shoulders, hips and
// wrists. Which way is the front comes from the rig too (core/rig/facing.h): elbows flex toward
// it, knees away from it.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/rig/facing.h"
#include "core/rig/joint_limits.h"
#include "core/rig/limb_limits.h"

namespace skin {

struct HumanoidLimitOptions {
  float elbowFlexion = glm::radians(150.0f), kneeFlexion = glm::radians(150.0f);
  float hyperExtension = glm::radians(5.0f);
  // Cones loose enough to stop only what no body does (an upper arm swung into the chest): they
  // are measured from the rest pose, which may be a T-pose or an A-pose.
  bool cones = true;
  float shoulderSwing = glm::radians(120.0f), shoulderTwist = glm::radians(90.0f);
  float hipSwing = glm::radians(120.0f), hipTwist = glm::radians(70.0f);
  float wristSwing = glm::radians(85.0f), wristTwist = glm::radians(80.0f);
};

struct InferredLimit {
  std::string bone;  // canonical: "leftLowerArm"
  int node = -1;
  JointLimit limit;
  bool hinge = false;
  HingeAxisFrom hingeFrom = HingeAxisFrom::Facing;  // hinges: where the axis came from
  glm::vec3 worldAxis{0};  // the hinge axis or the cone's twist axis in the world at rest (unit)
  float restFlexion = 0;   // hinges: how far the limb is flexed at rest (radians)
  // Hinges: where the limb's line ended (the next bone's rest position, or the centre of the
  // middle joint's children when the rig has none).
  glm::vec3 limbEnd{0};
  // The limb was found by its joints' names alone: matchHumanoid did not place it in the body's
  // chains (it hangs off another chain than the hips').
  bool byNames = false;
};

struct HumanoidLimits {
  JointLimits limits;
  std::vector<InferredLimit> joints;  // left side, then right: knee, elbow, then hip, shoulder, wrist
  std::vector<std::string> skipped;   // bones found but given no limit, each with why ("leftLowerLeg: ...")
  Facing facing;                      // the front the hinges were told
};

// The limits of `model`'s humanoid bones (`skin` as matchHumanoid takes it), from the rest pose.
HumanoidLimits inferHumanoidLimits(const Model& model, int skin = -1, const HumanoidLimitOptions& options = {});

}  // namespace skin
