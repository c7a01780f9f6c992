#pragma once
// Comparisons the core tests share.
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace skin::test {

inline float maxDiff(const glm::mat4& a, const glm::mat4& b) {
  float d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

}  // namespace skin::test
