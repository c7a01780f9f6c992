#pragma once
// LBS against DQS at one pose, the numbers the viewer's difference view and metrics panel show:
// per-vertex distance between the methods, the largest one, and the enclosed volume of each
// method relative to rest (for closed meshes only; open ones say so).
#include <vector>

#include "core/model.h"
#include "core/rig/pose.h"
#include "core/skinning/skin_model.h"

namespace skin {

struct MethodComparison {
  std::vector<std::vector<float>> distance;  // per draw, per vertex: |p_lbs - p_dqs|
  float largest = 0;                          // model units
  float modelSize = 0;                        // bounding-box diagonal at rest
  bool closed = false;                        // every skinned primitive is a closed surface
  double restVolume = 0, lbsVolume = 0, dqsVolume = 0;  // meaningful when closed
};

MethodComparison compareMethods(const Model& model, const std::vector<SkinnedDraw>& draws, const Pose& pose);

// The same for many poses of one model (the viewer, every frame the pose changes): what does
// not depend on the pose (closedness, rest volume, size) is measured once.
class MethodComparer {
 public:
  MethodComparer(const Model& model, const std::vector<SkinnedDraw>& draws);
  MethodComparison compare(const Model& model, const std::vector<SkinnedDraw>& draws, const Pose& pose) const;

 private:
  std::vector<char> closed_;  // per draw
  std::vector<std::vector<uint32_t>> triangles_;  // per draw, kept for the closed ones
  bool allClosed_ = false;
  double restVolume_ = 0;
  float modelSize_ = 0;
};

}  // namespace skin
