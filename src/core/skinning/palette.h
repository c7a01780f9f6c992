#pragma once
// Joint data computed once per frame per skin, in the forms the kernels read.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/math/dual_quat.h"

namespace skin {

enum class StretchKind : uint8_t {
  Identity,  // every joint rigid: DQS needs no scale phase
  Uniform,   // every joint has the same uniform scale s (e.g. a 100x armature): p' = DQ(s p)
  General,   // per-joint scale/shear: blended linearly (two-phase skinning)
};

struct DqsPalette {
  std::vector<DualQuat> rigid;       // per joint, unit, rotation and translation of M = [R|t] S
  std::vector<glm::mat3> stretch;    // per joint S (symmetric for proper matrices)
  std::vector<uint8_t> reflected;    // per joint: det(M) <= 0, vertices touching it use LBS
  std::vector<glm::mat4> matrices;   // per joint M itself, for the LBS fallback
  StretchKind stretchKind = StretchKind::Identity;
  float uniformScale = 1.0f;         // the common s when stretchKind == Uniform
  bool anyReflected = false;
  size_t size() const { return matrices.size(); }
};

DqsPalette makeDqsPalette(const std::vector<glm::mat4>& jointMatrices);

}  // namespace skin
