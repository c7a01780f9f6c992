#pragma once
// Vertex selection for weight work, free of GL: which vertices a screen rectangle or lasso
// holds (front-facing only, or through the mesh), growing and shrinking by mesh neighbours,
// selecting by a joint's influence. A selection is a flag per vertex of a primitive, and always
// holds every copy of a welded point (UV and normal seams split a surface point into several
// vertices, which must be selected as one): the functions below keep that.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/mesh/topology.h"
#include "core/model.h"

namespace skin::paint {

// Inside a closed polygon (window pixels), by the even-odd rule: a rectangle's four corners or
// a lasso's path.
bool insidePolygon(glm::vec2 p, const std::vector<glm::vec2>& polygon);

// The polygon's vertices: `posed` positions (world) projected by `viewProjection` into a
// viewport of `size` pixels (y down) that fall inside `polygon`; with `frontOnly`, only those
// whose posed normal faces `eye` (none given: every vertex faces it).
std::vector<uint32_t> verticesInPolygon(const std::vector<glm::vec3>& posed, const std::vector<glm::vec3>& normals,
                                        const glm::mat4& viewProjection, glm::vec2 size, const std::vector<glm::vec2>& polygon,
                                        bool frontOnly, const glm::vec3& eye);

// Flags for `vertices` and every welded copy of them (vertex count entries).
std::vector<char> selectionOf(const Topology& topology, size_t vertexCount, const std::vector<uint32_t>& vertices);

// One ring of mesh neighbours more (every point sharing an edge with a selected one), or less
// (a selected point with an unselected neighbour leaves). In place; true when it changed.
bool growSelection(const Topology& topology, std::vector<char>& selected);
bool shrinkSelection(const Topology& topology, std::vector<char>& selected);

// Every vertex where `joint` (a skin slot) weighs more than `threshold`.
std::vector<char> selectByInfluence(const Primitive& prim, uint16_t joint, float threshold);

// The selection's influences: per joint slot present, the average weight over the selected
// vertices (zero where a vertex lacks it) and the smallest and largest weight it takes.
struct InfluenceSummary {
  uint16_t joint = 0;
  float average = 0, min = 0, max = 0;
};
std::vector<InfluenceSummary> summarizeInfluences(const Primitive& prim, const std::vector<char>& selected);

}  // namespace skin::paint
