#include "core/anim/frame_rate.h"

#include <algorithm>
#include <cmath>

namespace skin {

std::optional<float> keyedFrameRate(const Animation& clip) {
  static const float kRates[] = {24, 25, 30, 48, 50, 60, 100, 120};
  float lo = INFINITY, hi = -INFINITY;
  for (const AnimSampler& s : clip.samplers)
    for (float t : s.times) lo = std::min(lo, t), hi = std::max(hi, t);
  if (!(hi - lo > 1e-6f)) return std::nullopt;  // keys at one time say nothing about a grid
  for (float rate : kRates) {
    bool onGrid = true;
    for (const AnimSampler& s : clip.samplers) {
      for (float t : s.times) {
        const double frame = static_cast<double>(t) * rate;
        if (std::abs(frame - std::round(frame)) > 0.02) {
          onGrid = false;
          break;
        }
      }
      if (!onGrid) break;
    }
    if (onGrid) return rate;
  }
  return std::nullopt;
}

}  // namespace skin
