#include "render/tonemap.h"

namespace skin::render {

const std::vector<TonemapOperator>& tonemapOperators() {
  static const std::vector<TonemapOperator> operators = {
      {"reinhard", "Reinhard", "c / (1.0 + c)", false},
      // Extended Reinhard: L (1 + L / Lw^2) / (1 + L) per channel, white point Lw maps to 1;
      // plain Reinhard is its Lw -> infinity limit.
      {"reinhard-ext", "Reinhard (white point)", "c * (1.0 + c / (u_white * u_white)) / (1.0 + c)", true},
      // ACES filmic, Narkowicz's fit.
      {"aces", "ACES", "(c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14)", false},
      {"none", "None (clamp)", "c", false},
  };
  return operators;
}

int findTonemap(const std::string& id) {
  const auto& t = tonemapOperators();
  for (size_t i = 0; i < t.size(); ++i)
    if (t[i].id == id) return static_cast<int>(i);
  return -1;
}

std::string tonemapIds(const std::string& separator) {
  std::string s;
  for (const auto& t : tonemapOperators()) s += (s.empty() ? "" : separator) + t.id;
  return s;
}

}  // namespace skin::render
