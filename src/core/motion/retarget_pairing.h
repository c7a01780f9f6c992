#pragma once
// Inside retargeting (retarget.h): a joint map resolved against both skeletons at rest, before
// any frame is solved: which target node each source node drives, the bone directions compared,
// the global alignment G of the two characters' frames, the per-joint alignments, and the leg
// lengths that scale root motion.
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/model.h"
#include "core/motion/joint_map.h"
#include "core/util/result.h"

namespace skin::retargeting {

struct DrivenJoint {
  std::string bone;          // canonical humanoid bone, "" when unknown
  int s = -1, t = -1;        // source and target nodes
  int sDir = -1, tDir = -1;  // nodes the bone points at on each side (-1: no direction)
  int attachedTo = -1;       // the humanoid parent's joint, when the target node does not hang below it
  int alignParent = -1;      // the joint whose alignment this one takes when it has no direction
  glm::quat align{1, 0, 0, 0};        // A: the target's rest bone direction onto G x the source's
  glm::quat afterSource{1, 0, 0, 0};  // Rs0^-1 G^-1 A Rt0: the target's world rotation is G Rs(t) afterSource
};

// A character's frame at rest in world space: up = the world axis nearest hips -> head, side =
// right -> left upper leg (else upper arm, shoulder) square to it, front = side x up.
struct CharacterFrame {
  glm::vec3 up{0, 1, 0}, side{1, 0, 0}, front{0, 0, 1};
};

struct Pairing {
  std::vector<DrivenJoint> joints;
  std::vector<glm::mat4> sourceRest, targetRest;  // world transforms at rest
  glm::quat G{1, 0, 0, 0};                        // source world frame onto the target's
  CharacterFrame source, target;
  double sourceLeg = 0, targetLeg = 0;  // upper + lower leg (else hip height); 0 when unknown
  int hips = -1;                        // index into joints, -1 when unmapped
  std::vector<int> feet;                // joints on the ground: feet and toes

  int jointOf(const std::string& bone) const;
};

// Entries naming a target node outside `skin` (>= 0) are skipped with a note; a target named twice
// is driven by its first entry. The map must have been validated against both models.
Pairing pairSkeletons(const Model& source, const Model& target, const JointMap& map, int skin,
                      std::vector<std::string>& notes);

// The rotation of a world matrix (scale removed; a mirrored one made proper).
glm::quat rotationOf(const glm::mat4& m);
inline glm::vec3 positionOf(const glm::mat4& m) { return glm::vec3(m[3]); }

}  // namespace skin::retargeting
