#include "core/math/transform.h"

#include <cmath>

#include "core/math/polar.h"

namespace skin {

glm::mat4 toMatrix(const Trs& trs) {
  glm::mat3 r = glm::mat3_cast(trs.rotation);
  glm::mat4 m(1.0f);
  for (int c = 0; c < 3; ++c) m[c] = glm::vec4(r[c] * trs.scale[c], 0.0f);
  m[3] = glm::vec4(trs.translation, 1.0f);
  return m;
}

Trs decompose(const glm::mat4& m) {
  Trs out;
  out.translation = glm::vec3(m[3]);
  glm::dmat3 a{glm::mat3(m)};
  PolarParts p = polarDecompose(a);
  // For a reflecting matrix the rotation is proper and the stretch carries the sign in x.
  const glm::dmat3& s = p.stretch;
  out.rotation = safeNormalize(glm::quat_cast(glm::mat3(p.rotation)));
  out.scale = glm::vec3(s[0][0], s[1][1], s[2][2]);
  return out;
}

glm::quat safeNormalize(const glm::quat& q) {
  float len2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(len2 > 1e-30f) || !std::isfinite(len2)) return glm::quat(1, 0, 0, 0);
  return q * (1.0f / std::sqrt(len2));
}

}  // namespace skin
