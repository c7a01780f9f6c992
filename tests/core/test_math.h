#pragma once
// Comparisons the core tests share.
#include <glm/glm.hpp>

#include "common/compare.h"

namespace skin::test {

// The largest component difference; NaN (which fails any bound) when a component is NaN.
inline float maxDiff(const glm::mat4& a, const glm::mat4& b) { return static_cast<float>(worstDifference(a, b)); }

}  // namespace skin::test
