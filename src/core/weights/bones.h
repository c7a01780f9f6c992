#pragma once
// Bones as segments for automatic weights, in the skinned mesh's bind space: each joint of a
// skin runs from its bind position (inverse of its inverse bind matrix) to its child's; with
// several children to the child the user picks, else to their centroid; a leaf continues its
// parent's direction for `leafLength` (0: half its parent bone, or 10% of the skeleton's size
// for a lone joint).
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "core/model.h"

namespace skin::weights {

struct Bone {
  int joint = 0;  // index into skin.joints
  glm::vec3 head{0.0f}, tail{0.0f};
  float length() const { return glm::length(tail - head); }
};

struct BoneOptions {
  float leafLength = 0;
  std::map<int, int> childChoice;  // joint -> the child joint (skin indices) its bone points to
};

std::vector<Bone> skinBones(const Model& model, const Skin& skin, const BoneOptions& options = {});

// The nearest point of the segment to p, and the distance.
glm::vec3 closestOnBone(const Bone& b, const glm::vec3& p);
float distanceToBone(const Bone& b, const glm::vec3& p);

}  // namespace skin::weights
