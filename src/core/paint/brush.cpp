#include "core/paint/brush.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/util/radix_sort.h"

namespace skin::paint {

const char* brushModeName(BrushMode m) {
  switch (m) {
    case BrushMode::Add: return "Add";
    case BrushMode::Subtract: return "Subtract";
    case BrushMode::Set: return "Set";
    case BrushMode::Smooth: return "Smooth";
  }
  return "";
}

const char* falloffName(Falloff f) {
  switch (f) {
    case Falloff::Smooth: return "Smooth";
    case Falloff::Linear: return "Linear";
    case Falloff::Constant: return "Constant";
  }
  return "";
}

float falloff(float t, Falloff f) {
  if (!(t < 1.0f)) return 0.0f;
  t = std::max(t, 0.0f);
  switch (f) {
    case Falloff::Constant: return 1.0f;
    case Falloff::Linear: return 1.0f - t;
    case Falloff::Smooth: {
      const float u = 1.0f - t;
      return u * u * (3.0f - 2.0f * u);
    }
  }
  return 0.0f;
}

namespace {

// Footprint points in ascending order, as the callers (and the undo records) expect them. Each
// (point, factor) pair travels as one 64-bit key, point in the high half, radix-sorted on the
// point: no index array and no indirection (a dab at 1M vertices sorts ten thousand points).
Footprint sortedByPoint(Footprint fp) {
  std::vector<uint64_t> keys(fp.points.size());
  for (size_t i = 0; i < keys.size(); ++i) {
    uint32_t bits;
    std::memcpy(&bits, &fp.factor[i], sizeof bits);
    keys[i] = uint64_t(fp.points[i]) << 32 | bits;
  }
  radixSort(keys, [](uint64_t k) { return static_cast<uint32_t>(k >> 32); });  // points are unique
  for (size_t i = 0; i < keys.size(); ++i) {
    fp.points[i] = static_cast<uint32_t>(keys[i] >> 32);
    const uint32_t bits = static_cast<uint32_t>(keys[i]);
    std::memcpy(&fp.factor[i], &bits, sizeof bits);
  }
  return fp;
}

}  // namespace

Brush perDab(const Brush& brush, float spacingOverRadius) {
  Brush b = brush;
  if (b.mode == BrushMode::Smooth || !(spacingOverRadius > 0.0f)) return b;
  // A point on the stroke's line is reached by dabs over a diameter, each weighted by the
  // falloff at its distance: in all, (the falloff's integral across the diameter) / spacing
  // dabs' worth. That integral is 1 for smooth and linear falloffs and 2 for constant.
  const float width = b.falloff == Falloff::Constant ? 2.0f : 1.0f;
  b.strength = std::clamp(brush.strength * spacingOverRadius / width, 0.0f, brush.strength);
  return b;
}

Footprint footprint(const Topology& topology, const std::vector<glm::vec3>& posed, const glm::vec3& center,
                    float radius, const Brush& brush, const PointLocator* locator) {
  Footprint fp;
  if (!(radius > 0.0f)) return fp;
  const float r2 = radius * radius;
  const float strength = std::clamp(brush.strength, 0.0f, 1.0f);
  auto consider = [&](uint32_t p) {
    // A welded point's vertices share a bind position and so a posed one; the first stands for all.
    const glm::vec3 d = posed[topology.members[p][0]] - center;
    const float d2 = glm::dot(d, d);
    if (d2 >= r2) return;
    const float f = falloff(std::sqrt(d2) / radius, brush.falloff) * strength;
    if (f <= 0.0f) return;
    fp.points.push_back(p);
    fp.factor.push_back(f);
  };
  if (locator && !locator->trees.empty() && locator->loose && locator->marks) {
    // Every point's first vertex is on a triangle of a tree or in the loose list, and a leaf
    // box holds its triangles' vertices, so the leaves meeting the sphere reach every point in it.
    VisitMarks& marks = *locator->marks;
    marks.begin(topology.points());
    for (const auto& tree : locator->trees)
      tree.bvh->forEachVertexNear(center, radius, [&](uint32_t local) {
        const uint32_t v = tree.first + local;
        const uint32_t p = topology.weld[v];
        if (topology.members[p][0] == v && marks.mark(p)) consider(p);
      });
    for (uint32_t p : *locator->loose) consider(p);
    return sortedByPoint(std::move(fp));
  }
  for (uint32_t p = 0; p < topology.points(); ++p) consider(p);
  return fp;
}

Footprint connectedFootprint(const Topology& topology, const std::vector<glm::vec3>& posed, uint32_t seed,
                             const glm::vec3& center, float radius, const Brush& brush, VisitMarks* marks) {
  Footprint fp;
  if (!(radius > 0.0f) || seed >= topology.points()) return fp;
  auto factorOf = [&](uint32_t p) {
    const float d = glm::length(posed[topology.members[p][0]] - center);
    return d < radius ? falloff(d / radius, brush.falloff) * std::clamp(brush.strength, 0.0f, 1.0f) : 0.0f;
  };
  VisitMarks local;
  VisitMarks& seen = marks ? *marks : local;
  seen.begin(topology.points());
  std::vector<uint32_t> stack{seed};
  seen.mark(seed);
  while (!stack.empty()) {
    const uint32_t p = stack.back();
    stack.pop_back();
    const float f = factorOf(p);
    if (f <= 0.0f && p != seed) continue;  // outside: its neighbours are reached another way or not at all
    if (f > 0.0f) {
      fp.points.push_back(p);
      fp.factor.push_back(f);
    }
    for (uint32_t q : topology.neighbours[p])
      if (seen.mark(q)) stack.push_back(q);
  }
  return sortedByPoint(std::move(fp));
}

namespace {

// The weight `brush` leaves at a point whose weight is `w`, at footprint factor `f` (not Smooth).
float brushed(const Brush& brush, float w, float f) {
  switch (brush.mode) {
    case BrushMode::Add: return w + f;
    case BrushMode::Subtract: return w - f;
    case BrushMode::Set: return w + (std::clamp(brush.value, 0.0f, 1.0f) - w) * f;
    case BrushMode::Smooth: break;
  }
  return w;
}

// Smooth's target weights: averages over neighbours, iterated on a working copy of the joint's
// weight field so that several iterations spread as far as they would on the whole mesh.
std::vector<float> smoothed(const Parts& parts, const Topology& topology, const Footprint& fp, const Brush& brush,
                            uint16_t joint) {
  std::unordered_map<uint32_t, float> field;
  auto weightAt = [&](uint32_t point) {
    auto it = field.find(point);
    if (it != field.end()) return it->second;
    const float w = weightOf(parts.read(topology.members[point][0]), joint);
    field.emplace(point, w);
    return w;
  };
  const int iterations = std::max(brush.smoothIterations, 1);
  std::vector<float> next(fp.points.size());
  for (int it = 0; it < iterations; ++it) {
    for (size_t i = 0; i < fp.points.size(); ++i) {
      const uint32_t p = fp.points[i];
      const float w = weightAt(p);
      const auto& nb = topology.neighbours[p];
      if (nb.empty()) {
        next[i] = w;
        continue;
      }
      float avg = 0;
      for (uint32_t q : nb) avg += weightAt(q);
      avg /= static_cast<float>(nb.size());
      next[i] = w + (avg - w) * fp.factor[i];
    }
    for (size_t i = 0; i < fp.points.size(); ++i) field[fp.points[i]] = next[i];
  }
  return next;
}

}  // namespace

std::vector<VertexChange> applyBrush(const Parts& parts, const Topology& topology, const Footprint& fp,
                                     const Brush& brush, uint16_t joint, const Rules& rules) {
  std::vector<VertexChange> changes;
  if (!parts.weighted() || fp.points.empty()) return changes;
  const bool smooth = brush.mode == BrushMode::Smooth;
  const std::vector<float> smoothTarget = smooth ? smoothed(parts, topology, fp, brush, joint) : std::vector<float>{};
  changes.reserve(fp.points.size());
  VertexChange c;
  for (size_t i = 0; i < fp.points.size(); ++i) {
    const auto& members = topology.members[fp.points[i]];
    float target = 0;
    for (size_t m = 0; m < members.size(); ++m) {
      c.vertex = members[m];
      c.before = parts.read(c.vertex);
      // The point's weight is its first vertex's (the others are seam copies).
      if (m == 0) target = smooth ? smoothTarget[i] : brushed(brush, weightOf(c.before, joint), fp.factor[i]);
      c.after = c.before;
      setWeight(c.after, joint, target, rules);
      if (c.after != c.before) changes.push_back(c);
    }
  }
  return changes;
}

void applyChanges(Primitive& prim, const std::vector<VertexChange>& changes, bool undo) {
  for (const auto& c : changes) write(prim, c.vertex, undo ? c.before : c.after);
}

std::vector<std::vector<VertexChange>> splitByPart(const Parts& parts, std::vector<VertexChange> changes) {
  std::vector<std::vector<VertexChange>> out(parts.count());
  if (parts.count() == 1) {
    out[0] = std::move(changes);
    return out;
  }
  for (auto& c : changes) {
    const auto [part, v] = parts.local(c.vertex);
    c.vertex = v;
    out[part].push_back(std::move(c));
  }
  return out;
}

}  // namespace skin::paint
