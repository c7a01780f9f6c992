#pragma once
// The canonical humanoid skeleton retargeting maps between (VRM 1.0's bone names: hips, spine,
// chest, upperChest, neck, head, and per side shoulder, upperArm, lowerArm, hand, upperLeg,
// lowerLeg, foot, toes), and finding those bones in any rig by its joint names and structure.
//
// Names alone are ambiguous across conventions: CMU's "LeftShoulder" is an upper arm (its parent
// "LeftCollar" is the clavicle) while Mixamo's "LeftShoulder" is a clavicle (its child "LeftArm" is
// the upper arm). So names only propose candidates; the bones are then assigned chain by chain
// from the hips (spine to head, shoulder to hand, upper leg to toes), each bone a descendant of the
// one before it, choosing the assignment that explains the most joints. A VRM's own humanoid map
// is taken as it is.
#include <string>
#include <vector>

#include "core/model.h"

namespace skin {

enum class Side { Center, Left, Right };

struct HumanoidBone {
  const char* name;    // "leftUpperArm"
  const char* parent;  // the canonical parent ("leftShoulder"), "" for the hips
  const char* next;    // the bone this one points at (its main child: "leftLowerArm"), "" at chain ends
};

// Every canonical bone, parents before children.
const std::vector<HumanoidBone>& humanoidBones();
// Index into humanoidBones(), or -1 for a name that is none of them.
int humanoidBoneIndex(const std::string& name);
// The limb bones the quality report summarises: upper and lower arms and legs.
bool isLimbBone(const std::string& bone);

// What a joint name says, conventions removed: lower case, no separators, no namespace
// ("mixamorig:", "Armature|"), no rig prefixes ("Bip01 ", "DEF-"), no exporter's counter after
// the side ("DEF-thigh.L_023"), and the side apart.
// "mixamorig:LeftUpLeg" -> {Left, "upleg"}, "upper_arm.L" -> {Left, "upperarm"}.
struct NormalisedName {
  Side side = Side::Center;
  std::string core;
  bool weakSide = false;  // the side came from a bare lower-case l/r glued to the word ("lhand")
};
// Every reading of the name worth trying, the most literal first ("lhand" reads as
// {Center, "lhand"} and {Left, "hand"}).
std::vector<NormalisedName> normaliseBoneName(const std::string& name);

struct NameCandidate {
  std::string bone;  // canonical
  float confidence;  // 1 for an unambiguous alias, less where the name could be another bone too
};
// The canonical bones a joint name may stand for, best first; empty when it names none.
std::vector<NameCandidate> boneCandidates(const std::string& name);

// The canonical bones found in a model.
struct HumanoidMatch {
  std::vector<int> node;          // per humanoidBones() entry: the node, or -1
  std::vector<float> confidence;  // per entry: 1 exact alias with consistent structure, lower for guesses
  int nodeOf(const std::string& bone) const;
};

// The model's humanoid bones. Only joints of `skin` are considered (-1: of any skin; a model with
// no skins: every node). A VRM's humanBones are taken with confidence 1.
HumanoidMatch matchHumanoid(const Model& model, int skin = -1);

}  // namespace skin
