#include "core/paint/parts.h"

#include <algorithm>

#include "core/mesh/bounds.h"

namespace skin::paint {

Parts::Parts(const Primitive& one) : parts_{&one}, first_{0, static_cast<uint32_t>(one.vertexCount())} {}

Parts::Parts(const std::vector<const Primitive*>& parts) : parts_(parts), first_{0} {
  for (const Primitive* p : parts_) first_.push_back(first_.back() + static_cast<uint32_t>(p->vertexCount()));
}

std::pair<size_t, uint32_t> Parts::local(uint32_t vertex) const {
  if (parts_.size() == 1) return {0, vertex};
  // The last part whose first vertex is at or before `vertex`.
  const size_t i = static_cast<size_t>(std::upper_bound(first_.begin(), first_.end() - 1, vertex) - first_.begin()) - 1;
  return {i, vertex - first_[i]};
}

Influences Parts::read(uint32_t vertex) const {
  const auto [i, v] = local(vertex);
  return paint::read(*parts_[i], v);
}

glm::vec3 Parts::position(uint32_t vertex) const {
  const auto [i, v] = local(vertex);
  return parts_[i]->positions[v];
}

bool Parts::weighted() const {
  return !parts_.empty() && std::all_of(parts_.begin(), parts_.end(), [](const Primitive* p) { return p->influences > 0; });
}

Topology weldParts(const Parts& parts) {
  if (parts.count() == 1) return weldTopology(parts.part(0));
  // One primitive holding every part's positions and triangles, renumbered: welding it is
  // welding the parts together.
  Primitive whole;
  std::vector<const std::vector<glm::vec3>*> positions;
  for (size_t i = 0; i < parts.count(); ++i) {
    positions.push_back(&parts.part(i).positions);
    for (uint32_t t : parts.part(i).triangles()) whole.indices.push_back(parts.first(i) + t);
  }
  whole.positions = joinParts(positions);
  // No triangles anywhere: points, not the non-indexed triangle list an empty index list means.
  if (whole.indices.empty()) whole.mode = PrimitiveMode::Points;
  return buildTopology(whole, weldTolerance(boundsOf(whole.positions).diagonal()));
}

}  // namespace skin::paint
