#include "core/skinning/influence_packing.h"

#include <algorithm>
#include <numeric>

namespace skin {

namespace {
constexpr int kSlots = 8;
}  // namespace

PackedInfluences packInfluences(const uint16_t* joints, const float* weights, size_t n, int k) {
  PackedInfluences out;
  out.joints.resize(n * kSlots);
  out.weights.resize(n * kSlots);
  out.reducedVertices = packInfluencesInto(joints, weights, n, k, out.joints.data(), out.weights.data());
  return out;
}

size_t packInfluencesInto(const uint16_t* joints, const float* weights, size_t n, int k, uint16_t* outJoints,
                          float* outWeights) {
  size_t reduced = 0;
  std::vector<int> order(static_cast<size_t>(std::max(k, 0)));
  for (size_t v = 0; v < n; ++v) {
    const uint16_t* j = joints + v * k;
    const float* w = weights + v * k;
    uint16_t* oj = outJoints + v * kSlots;
    float* ow = outWeights + v * kSlots;
    std::fill(oj, oj + kSlots, uint16_t{0});
    std::fill(ow, ow + kSlots, 0.0f);
    int nonZero = 0;
    for (int i = 0; i < k; ++i) nonZero += w[i] != 0.0f;
    if (nonZero <= kSlots) {
      // Keep the slots in their order, so the shader's pivot rule sees what the CPU sees.
      for (int i = 0, s = 0; i < k && s < kSlots; ++i)
        if (k <= kSlots || w[i] != 0.0f) {
          oj[s] = j[i];
          ow[s++] = w[i];
        }
      continue;
    }
    ++reduced;
    std::iota(order.begin(), order.end(), 0);
    // Largest first; equal weights keep their file order so the result is deterministic.
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return w[a] > w[b]; });
    float sum = 0;
    for (int s = 0; s < kSlots; ++s) sum += w[order[s]];
    std::sort(order.begin(), order.begin() + kSlots);  // back to file order
    for (int s = 0; s < kSlots; ++s) {
      oj[s] = j[order[s]];
      ow[s] = w[order[s]] / sum;
    }
  }
  return reduced;
}

}  // namespace skin
