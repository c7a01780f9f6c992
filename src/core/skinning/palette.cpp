#include "core/skinning/palette.h"

#include <cmath>

namespace skin {

DqsPalette makeDqsPalette(const std::vector<glm::mat4>& m) {
  DqsPalette p;
  p.matrices = m;
  p.rigid.resize(m.size());
  p.stretch.resize(m.size());
  p.reflected.resize(m.size());
  for (size_t j = 0; j < m.size(); ++j) {
    SplitJoint s = splitJointMatrix(m[j]);
    p.rigid[j] = s.rigid;
    p.stretch[j] = s.stretch;
    p.reflected[j] = s.reflected;
    p.anyReflected |= s.reflected;
  }
  // Classify the stretch part: a tolerance of 1e-5 relative hides float noise (scale 1 +- 2e-5 is
  // common in exported rigs) without hiding real scale.
  bool identity = true, uniform = true;
  float s0 = m.empty() ? 1.0f : p.stretch[0][0][0];
  for (size_t j = 0; j < m.size(); ++j) {
    if (p.reflected[j]) continue;
    const glm::mat3& s = p.stretch[j];
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) {
        float id = c == r ? 1.0f : 0.0f;
        float un = c == r ? s0 : 0.0f;
        if (std::abs(s[c][r] - id) > 1e-5f) identity = false;
        if (std::abs(s[c][r] - un) > 1e-5f * std::max(1.0f, std::abs(s0))) uniform = false;
      }
  }
  p.stretchKind = identity ? StretchKind::Identity : uniform ? StretchKind::Uniform : StretchKind::General;
  p.uniformScale = identity ? 1.0f : s0;
  return p;
}

}  // namespace skin
