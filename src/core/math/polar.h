#pragma once
// Polar decomposition A = R * S (R orthogonal, S symmetric positive semi-definite), the split
// that two-phase DQS needs: the rigid part R is blended as dual quaternions, S linearly.
#include <glm/glm.hpp>

namespace skin {

struct PolarParts {
  glm::dmat3 rotation{1.0};  // proper rotation (det +1), even when A reflects
  glm::dmat3 stretch{1.0};   // rotation^T * A; symmetric when A does not reflect
  bool reflected = false;    // det(A) < 0: no proper R with symmetric S exists
  bool singular = false;     // |det(A)| ~ 0
};

// Higham's scaled Newton iteration, converges in < 10 steps for well-conditioned input.
PolarParts polarDecompose(const glm::dmat3& a);

}  // namespace skin
