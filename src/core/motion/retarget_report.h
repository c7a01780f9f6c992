#pragma once
// Inside retargeting (retarget.h): the quality report, measured on the solved frames: bone
// directions of source and target per mapped joint, and the target's feet while the source's
// are planted.
#include <vector>

#include <glm/glm.hpp>

#include "core/model.h"
#include "core/motion/retarget.h"
#include "core/motion/retarget_pairing.h"

namespace skin::retargeting {

// World transforms at every output frame: the source's nodes the pairing uses (slot per node,
// -1 for others), the target's every node.
struct SolvedFrames {
  int frames = 0;
  double fps = 0;
  std::vector<int> sourceSlot;
  std::vector<int> sourceNodes;
  std::vector<glm::mat4> source;               // frames x sourceNodes.size()
  std::vector<std::vector<glm::mat4>> target;  // per frame, per target node
  const glm::mat4& sourceAt(int f, int node) const { return source[f * sourceNodes.size() + sourceSlot[node]]; }
};

// Fills the report's joints, limb summary and foot figures (not frames, fps, scale).
void measureReport(const Model& source, const Model& target, const Pairing& pairing, const SolvedFrames& solved,
                   RetargetReport& report);

}  // namespace skin::retargeting
