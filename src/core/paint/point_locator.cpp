#include "core/paint/point_locator.h"

#include <algorithm>

namespace skin::paint {

void VisitMarks::begin(size_t points) {
  if (stamp_.size() < points) stamp_.resize(points, epoch_);
  if (++epoch_ == 0) {  // wrapped after 4 billion searches: old stamps could read as this one
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    epoch_ = 1;
  }
}

std::vector<uint32_t> loosePoints(const Topology& topology, const std::vector<uint32_t>& indices) {
  std::vector<char> used(topology.weld.size(), 0);
  for (uint32_t i : indices)
    if (i < used.size()) used[i] = 1;
  std::vector<uint32_t> out;
  for (uint32_t p = 0; p < topology.points(); ++p)
    if (!used[topology.members[p][0]]) out.push_back(p);
  return out;
}

}  // namespace skin::paint
