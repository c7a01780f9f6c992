#pragma once
// Unit dual quaternions for rigid transforms (Kavan et al. 2008): q = real + eps * dual,
// dual = 0.5 * (0, t) * real.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skin {

struct DualQuat {
  glm::quat real{1, 0, 0, 0};
  glm::quat dual{0, 0, 0, 0};
};

DualQuat dualQuatFromRigid(const glm::quat& rotation, const glm::vec3& translation);
// Matrix must be rigid (orthonormal 3x3, no reflection); use splitJointMatrix otherwise.
DualQuat dualQuatFromMatrix(const glm::mat4& rigid);
glm::mat4 toMatrix(const DualQuat& dq);  // normalises first
DualQuat normalize(const DualQuat& dq);
glm::vec3 translationOf(const DualQuat& unit);
// Applies a unit dual quaternion to a point and to a direction.
glm::vec3 transformPoint(const DualQuat& unit, const glm::vec3& p);
glm::vec3 rotateVector(const glm::quat& unit, const glm::vec3& v);

// A joint matrix split for two-phase skinning: M = [R | t] * [S | 0], with S the stretch
// (scale and shear) applied first in bind space, R | t rigid.
struct SplitJoint {
  DualQuat rigid;
  glm::mat3 stretch{1.0f};
  bool reflected = false;  // det < 0: no rigid part; skinning falls back to LBS
};
SplitJoint splitJointMatrix(const glm::mat4& jointMatrix);

}  // namespace skin
