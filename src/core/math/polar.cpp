#include "core/math/polar.h"

#include <cmath>

namespace skin {

PolarParts polarDecompose(const glm::dmat3& a) {
  PolarParts out;
  double det = glm::determinant(a);
  double scale = std::cbrt(std::abs(det));
  if (!(std::abs(det) > 1e-30) || !std::isfinite(det)) {
    out.singular = true;
    out.reflected = det < 0;
    out.rotation = glm::dmat3(1.0);
    out.stretch = a;
    return out;
  }
  out.reflected = det < 0;
  // Work on A * diag(-1,1,1) when reflected so that the iteration returns a proper rotation.
  glm::dmat3 work = a;
  if (out.reflected) work[0] = -work[0];
  glm::dmat3 r = work / scale;
  for (int i = 0; i < 30; ++i) {
    glm::dmat3 rit = glm::transpose(glm::inverse(r));
    // Scaling by the determinant ratio speeds up convergence (Higham 1986).
    double g = std::cbrt(std::abs(glm::determinant(rit)) / std::abs(glm::determinant(r)));
    glm::dmat3 next = 0.5 * (r * std::sqrt(g) + rit / std::sqrt(g));
    double diff = 0;
    for (int c = 0; c < 3; ++c) diff += glm::length(next[c] - r[c]);
    r = next;
    if (diff < 1e-13) break;
  }
  out.rotation = r;
  out.stretch = glm::transpose(r) * a;
  return out;
}

}  // namespace skin
