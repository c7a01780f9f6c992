#pragma once
// Morph targets, applied before skinning: p = p0 + sum_i w_i dp_i (likewise normals, tangents).
#include <vector>

#include "core/model.h"

namespace skin {

struct MorphedAttributes {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec4> tangents;
};

// True when any weight is non-zero for a target that has data; otherwise `out` is untouched and
// callers use the primitive's own arrays.
bool applyMorphTargets(const Primitive& prim, const std::vector<float>& weights, MorphedAttributes& out);

}  // namespace skin
