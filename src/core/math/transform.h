#pragma once
// Local transforms as glTF stores them: translation, rotation (unit quaternion), scale.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skin {

struct Trs {
  glm::vec3 translation{0.0f};
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // glm order: w, x, y, z
  glm::vec3 scale{1.0f};
  bool operator==(const Trs&) const = default;
};

// parentFromLocal = T * R * S (glTF node transform order).
glm::mat4 toMatrix(const Trs& trs);

// Inverse of toMatrix for matrices without shear: polar decomposition keeps the rotation
// orthonormal even when the matrix carries float noise; a negative determinant goes into
// the scale's x so that T*R*S still reproduces the matrix.
Trs decompose(const glm::mat4& m);

// Quaternion normalised, with the identity for a zero or non-finite input.
glm::quat safeNormalize(const glm::quat& q);

}  // namespace skin
