#pragma once
// Motion from one skeleton onto another (a BVH capture onto a glTF rig, or one rig's clip onto
// another): a new clip of the target whose limbs point where the source's do.
//
// Everything happens in world space at each model's rest pose (the file's node transforms):
// - Global alignment G: each character's frame from its rest pose, up = the world axis nearest
//   hips -> head, side = right -> left upper leg (else upper arm, shoulder), front = side x up
//   (rigs whose nodes turn Z-up into Y-up, or that face -Z, are handled alike).
// - Per mapped joint, the bone direction is the joint -> the next mapped joint down its chain
//   (the same humanoid bone on both sides; zero-length bones skipped), else the joint's own
//   child. A_j turns the target's rest direction onto G x the source's rest direction, and the
//   target's world rotation at time t is  G Rs(t) Rs0^-1 G^-1  A_j  Rt0: the source's rotation
//   relative to its rest pose, expressed in the aligned frame, so limbs point where the source's
//   point and twist about the bone follows the source. World rotations become local ones parents
//   first; unmapped target joints keep their rest pose.
// - Root motion: the target hips follow the source hips' displacement times the scale (target
//   leg length / source leg length unless given), horizontally from the target's rest place,
//   vertically their height over the source's ground (the lowest its feet get); then the clip
//   is lifted so that the lowest the target's feet get is where they stand at rest.
// - A mapped joint that is not below its humanoid parent in the target's hierarchy (feet that are
//   IK targets under the root, as in RobotExpressive) is moved with that parent: translation keys
//   keep it where it sits relative to the parent at rest.
#include <string>
#include <vector>

#include "core/model.h"
#include "core/motion/joint_map.h"
#include "core/util/result.h"

namespace skin {

struct RetargetOptions {
  int skin = -1;      // only this target skin's joints are driven; -1 all
  double scale = 0;   // target units per source unit for root motion; 0 = leg length ratio
  double fps = 0;     // output key rate; 0 = the source's frame rate
};

struct JointDirectionError {
  std::string bone, source, target;
  double meanDeg = 0, maxDeg = 0;  // angle between the source's (aligned) and the target's bone direction
};

struct RetargetReport {
  std::vector<JointDirectionError> joints;  // mapped joints with a bone direction on both sides
  // Over the upper and lower arms and legs, every frame: NaN when none is mapped.
  double limbMeanDeg = 0, limbMaxDeg = 0;
  // Mean target foot speed, in target leg lengths per second, over the frames where the source's
  // foot is planted: moving slower than kPlantedSpeed source leg lengths per second and within
  // kPlantedHeight leg lengths of the lowest that foot gets. NaN when no foot is mapped or planted.
  double footSkating = 0;
  int plantedFrames = 0;  // foot-frames counted (both feet)
  // The source's own foot speed over those frames, in source leg lengths per second: what a
  // perfect retarget would show (the capture's feet are never quite still).
  double sourceFootSpeed = 0;
  double scale = 1;       // root motion scale used
  double fps = 0;
  int frames = 0;
  static constexpr double kPlantedSpeed = 0.25, kPlantedHeight = 0.05;
};

struct RetargetResult {
  Animation clip;  // LINEAR keys, one per output frame; named after the motion; fileIndex -1, edited
  RetargetReport report;
  std::vector<std::string> notes;  // what was assumed (scale, facing), what was left out
};

// `map` names source and target joints (joint_map.h); it is validated against both models.
Result<RetargetResult> retarget(const Model& source, const Animation& motion, const Model& target, const JointMap& map,
                                const RetargetOptions& options = {});

// Per joint, then exactly these two last lines (scripts read them):
//   limb direction error: mean M deg, max X deg
//   foot skating: S leg lengths per second
std::string formatReport(const RetargetReport& report);

}  // namespace skin
