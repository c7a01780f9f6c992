#include "app/view_options.h"

#include <algorithm>

namespace skin::app {

bool validViewportCount(int n) { return std::find(kViewportLayouts.begin(), kViewportLayouts.end(), n) != kViewportLayouts.end(); }

std::vector<Method> shownMethods(const ViewOptions& v) {
  const int n = std::clamp(v.viewportCount, 1, kMaxViewports);
  return std::vector<Method>(v.methods.begin(), v.methods.begin() + n);
}

std::vector<Method> measuredMethods(const ViewOptions& v) {
  std::vector<Method> out;
  auto add = [&](Method m) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  };
  for (Method m : shownMethods(v)) add(m);
  // The panel always gives the largest distance between the pair, so both are measured.
  add(v.differencePair.first);
  add(v.differencePair.second);
  return out;
}

}  // namespace skin::app
