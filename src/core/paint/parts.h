#pragma once
// Several primitives painted as one surface: the primitives one node draws, such as a body and
// the glove or shirt an exporter split off by material. Their vertices are numbered one part
// after another, and welding by position joins the seams between parts as it joins UV seams
// inside one, so that a brush, a smooth or a fill crosses from one part to the next as over one
// mesh. A single primitive is the surface of one part, numbered as itself: every painting
// function that takes Parts takes a Primitive too.
#include <cstdint>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/topology.h"
#include "core/model.h"
#include "core/paint/influences.h"

namespace skin::paint {

class Parts {
 public:
  Parts(const Primitive& one);  // NOLINT(google-explicit-constructor): a primitive is a surface of one part
  explicit Parts(const std::vector<const Primitive*>& parts);

  size_t count() const { return parts_.size(); }
  const Primitive& part(size_t i) const { return *parts_[i]; }
  // The number of part `i`'s first vertex across the parts.
  uint32_t first(size_t i) const { return first_[i]; }
  size_t vertexCount() const { return first_.back(); }
  // The part holding `vertex` (numbered across the parts) and the vertex's index in that part.
  std::pair<size_t, uint32_t> local(uint32_t vertex) const;
  Influences read(uint32_t vertex) const;
  glm::vec3 position(uint32_t vertex) const;
  // Every part has influence slots (a part without any cannot be painted, nor can the whole).
  bool weighted() const;

 private:
  std::vector<const Primitive*> parts_;
  std::vector<uint32_t> first_;  // count() + 1 entries: the last is the vertex count
};

// The surface welded across its parts at weldTolerance of the whole's size; for one part,
// exactly weldTopology of it.
Topology weldParts(const Parts& parts);

// Per-part arrays (positions, normals, flags) laid one after another in the parts' numbering.
template <class T>
std::vector<T> joinParts(const std::vector<const std::vector<T>*>& arrays) {
  size_t n = 0;
  for (const auto* a : arrays) n += a->size();
  std::vector<T> out;
  out.reserve(n);
  for (const auto* a : arrays) out.insert(out.end(), a->begin(), a->end());
  return out;
}

}  // namespace skin::paint
