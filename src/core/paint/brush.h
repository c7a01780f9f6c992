#pragma once
// Weight-paint brushes as pure functions: which surface points a dab reaches and how strongly
// (the footprint, measured on the posed mesh the user sees), and what each brush does to the
// selected joint's weight there. The caller turns the changes into one undoable edit per stroke.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/paint/influences.h"
#include "core/paint/parts.h"
#include "core/paint/point_locator.h"
#include "core/paint/topology.h"

namespace skin::paint {

enum class BrushMode { Add, Subtract, Set, Smooth };
enum class Falloff { Smooth, Linear, Constant };
const char* brushModeName(BrushMode m);
const char* falloffName(Falloff f);

struct Brush {
  BrushMode mode = BrushMode::Add;
  Falloff falloff = Falloff::Smooth;
  float strength = 0.5f;   // 0..1, per dab
  float value = 1.0f;      // the weight Set moves toward
  int smoothIterations = 1;
};

// 1 at the centre, 0 at the rim: smooth (smoothstep), linear, or constant (1 inside).
float falloff(float distanceOverRadius, Falloff f);

// The brush one dab of a stroke applies when dabs fall `spacingOverRadius` radii apart: Add,
// Subtract and Set take their strength in proportion (over the falloff's width), so that a
// stroke passing once over a point gives it about `strength` in all, whatever the spacing, as
// Blender's brushes do; at strength 0.5 one short stroke no longer saturates a vertex. Smooth
// keeps its strength (it converges on the neighbours' average rather than adding up).
Brush perDab(const Brush& brush, float spacingOverRadius);

// Welded points within `radius` of `center` (world) on `posed` (per vertex, world), each with
// strength x falloff. Sorted by point. With a locator the search visits only the tree's leaves
// near the sphere (the same points as without, at a cost that follows the footprint); without,
// every point is measured.
struct Footprint {
  std::vector<uint32_t> points;
  std::vector<float> factor;
};
Footprint footprint(const Topology& topology, const std::vector<glm::vec3>& posed, const glm::vec3& center,
                    float radius, const Brush& brush, const PointLocator* locator = nullptr);

// The same, restricted to the surface connected to `seedPoint` within the sphere: what is under
// the cursor, not another limb or the far side that the sphere also reaches. It walks from the
// seed, so it costs what it reaches; `marks` (scratch kept between dabs) saves clearing a
// mesh-sized array each time.
Footprint connectedFootprint(const Topology& topology, const std::vector<glm::vec3>& posed, uint32_t seedPoint,
                             const glm::vec3& center, float radius, const Brush& brush, VisitMarks* marks = nullptr);

struct VertexChange {
  uint32_t vertex = 0;
  Influences before, after;
};

// The changes a brush makes over a footprint to `joint`'s weight, for every vertex of each
// point (seams stay welded, across parts too). Vertices whose influences do not change are left
// out; vertices are numbered as `parts` numbers them.
std::vector<VertexChange> applyBrush(const Parts& parts, const Topology& topology, const Footprint& footprint,
                                     const Brush& brush, uint16_t joint, const Rules& rules);

// Writes changes into the primitive (after, or before when undoing).
void applyChanges(Primitive& prim, const std::vector<VertexChange>& changes, bool undo = false);

// Changes numbered across `parts` as each part's own changes, in its numbering (part order).
std::vector<std::vector<VertexChange>> splitByPart(const Parts& parts, std::vector<VertexChange> changes);

}  // namespace skin::paint
