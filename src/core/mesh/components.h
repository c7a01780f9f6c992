#pragma once
// Connected components (islands) of a graph given by adjacency lists, such as welded points and
// their edge neighbours (core/mesh/topology.h). Automatic weights need them because a solve on
// the surface only spreads within an island: one that holds no constraint must be reported and
// handled on its own instead of being left undetermined.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace skin {

struct Components {
  std::vector<uint32_t> of;                    // point -> its component
  std::vector<std::vector<uint32_t>> members;  // component -> its points, ascending
  size_t count() const { return members.size(); }
};

// `neighbours[p]`: the points joined to p (each edge listed from both ends). Components are
// numbered in order of their lowest point, so the numbering does not depend on the search.
Components connectedComponents(const std::vector<std::vector<uint32_t>>& neighbours);

}  // namespace skin
