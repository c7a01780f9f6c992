#include "core/mesh/components.h"

#include <algorithm>

namespace skin {

Components connectedComponents(const std::vector<std::vector<uint32_t>>& neighbours) {
  constexpr uint32_t kUnseen = 0xFFFFFFFFu;
  const size_t n = neighbours.size();
  Components c;
  c.of.assign(n, kUnseen);
  std::vector<uint32_t> stack;  // iterative: a long strip must not overflow the call stack
  for (size_t seed = 0; seed < n; ++seed) {
    if (c.of[seed] != kUnseen) continue;
    const uint32_t id = static_cast<uint32_t>(c.members.size());
    std::vector<uint32_t>& members = c.members.emplace_back();
    c.of[seed] = id;
    stack.assign(1, static_cast<uint32_t>(seed));
    while (!stack.empty()) {
      const uint32_t p = stack.back();
      stack.pop_back();
      members.push_back(p);
      for (uint32_t q : neighbours[p])
        if (c.of[q] == kUnseen) {
          c.of[q] = id;
          stack.push_back(q);
        }
    }
    std::sort(members.begin(), members.end());
  }
  return c;
}

}  // namespace skin
