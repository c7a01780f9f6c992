#include "core/mesh/morph.h"

namespace skin {

bool applyMorphTargets(const Primitive& prim, const std::vector<float>& weights, MorphedAttributes& out) {
  bool any = false;
  for (size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) any |= weights[t] != 0.0f;
  if (!any) return false;
  out.positions = prim.positions;
  out.normals = prim.normals;
  out.tangents = prim.tangents;
  for (size_t t = 0; t < prim.targets.size() && t < weights.size(); ++t) {
    const float w = weights[t];
    if (w == 0.0f) continue;
    const MorphTarget& mt = prim.targets[t];
    for (size_t i = 0; i < mt.positions.size() && i < out.positions.size(); ++i) out.positions[i] += w * mt.positions[i];
    for (size_t i = 0; i < mt.normals.size() && i < out.normals.size(); ++i) out.normals[i] += w * mt.normals[i];
    for (size_t i = 0; i < mt.tangents.size() && i < out.tangents.size(); ++i)
      out.tangents[i] += glm::vec4(w * mt.tangents[i], 0.0f);
  }
  for (auto& n : out.normals) {
    float l = glm::length(n);
    if (l > 1e-20f) n /= l;
  }
  return true;
}

}  // namespace skin
