#include "core/math/dual_quat.h"

#include <cmath>

#include "core/math/polar.h"
#include "core/math/transform.h"

namespace skin {

DualQuat dualQuatFromRigid(const glm::quat& r, const glm::vec3& t) {
  DualQuat dq;
  dq.real = r;
  dq.dual = (glm::quat(0.0f, t.x, t.y, t.z) * r) * 0.5f;
  return dq;
}

DualQuat dualQuatFromMatrix(const glm::mat4& m) {
  glm::quat r = safeNormalize(glm::quat_cast(glm::mat3(m)));
  return dualQuatFromRigid(r, glm::vec3(m[3]));
}

DualQuat normalize(const DualQuat& dq) {
  float n = glm::length(dq.real);
  if (!(n > 1e-20f)) return DualQuat{};
  DualQuat out;
  out.real = dq.real / n;
  out.dual = dq.dual / n;
  // Remove the component of dual along real so that real . dual = 0 (unit dual quaternion).
  float d = glm::dot(out.real, out.dual);
  out.dual = out.dual - out.real * d;
  return out;
}

glm::vec3 translationOf(const DualQuat& u) {
  glm::quat t = (u.dual * 2.0f) * glm::conjugate(u.real);
  return glm::vec3(t.x, t.y, t.z);
}

glm::mat4 toMatrix(const DualQuat& dq) {
  DualQuat u = normalize(dq);
  glm::mat4 m = glm::mat4_cast(u.real);
  m[3] = glm::vec4(translationOf(u), 1.0f);
  return m;
}

glm::vec3 rotateVector(const glm::quat& q, const glm::vec3& v) {
  glm::vec3 u(q.x, q.y, q.z);
  glm::vec3 t = 2.0f * glm::cross(u, v);
  return v + q.w * t + glm::cross(u, t);
}

glm::vec3 transformPoint(const DualQuat& u, const glm::vec3& p) {
  return rotateVector(u.real, p) + translationOf(u);
}

SplitJoint splitJointMatrix(const glm::mat4& m) {
  SplitJoint out;
  PolarParts p = polarDecompose(glm::dmat3(glm::mat3(m)));
  out.reflected = p.reflected || p.singular;
  glm::quat r = safeNormalize(glm::quat_cast(glm::mat3(p.rotation)));
  out.rigid = dualQuatFromRigid(r, glm::vec3(m[3]));
  out.stretch = glm::mat3(p.stretch);
  return out;
}

}  // namespace skin
