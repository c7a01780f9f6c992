#include "core/paint/selection.h"

#include <algorithm>
#include <map>

#include "core/paint/influences.h"

namespace skin::paint {

bool insidePolygon(glm::vec2 p, const std::vector<glm::vec2>& poly) {
  bool inside = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const glm::vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

std::vector<uint32_t> verticesInPolygon(const std::vector<glm::vec3>& posed, const std::vector<glm::vec3>& normals,
                                        const glm::mat4& viewProjection, glm::vec2 size, const std::vector<glm::vec2>& polygon,
                                        bool frontOnly, const glm::vec3& eye) {
  std::vector<uint32_t> out;
  if (polygon.size() < 3) return out;
  // The polygon's bounds first: most vertices of a large mesh fall outside them.
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (glm::vec2 p : polygon) lo = glm::min(lo, p), hi = glm::max(hi, p);
  for (size_t v = 0; v < posed.size(); ++v) {
    const glm::vec4 clip = viewProjection * glm::vec4(posed[v], 1.0f);
    if (clip.w <= 1e-9f) continue;  // behind the eye
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const glm::vec2 px((ndc.x * 0.5f + 0.5f) * size.x, (0.5f - 0.5f * ndc.y) * size.y);
    if (px.x < lo.x || px.y < lo.y || px.x > hi.x || px.y > hi.y || !insidePolygon(px, polygon)) continue;
    if (frontOnly && v < normals.size() && glm::dot(normals[v], eye - posed[v]) <= 0.0f) continue;
    out.push_back(static_cast<uint32_t>(v));
  }
  return out;
}

std::vector<char> selectionOf(const Topology& t, size_t vertexCount, const std::vector<uint32_t>& vertices) {
  std::vector<char> selected(vertexCount, 0);
  for (uint32_t v : vertices)
    if (v < t.weld.size())
      for (uint32_t m : t.members[t.weld[v]]) selected[m] = 1;
  return selected;
}

namespace {

// Per welded point: selected (all its copies are, as selections keep them).
std::vector<char> pointsOf(const Topology& t, const std::vector<char>& selected) {
  std::vector<char> points(t.points(), 0);
  for (size_t v = 0; v < selected.size() && v < t.weld.size(); ++v)
    if (selected[v]) points[t.weld[v]] = 1;
  return points;
}

bool setFromPoints(const Topology& t, const std::vector<char>& points, std::vector<char>& selected) {
  bool changed = false;
  for (size_t p = 0; p < points.size(); ++p)
    for (uint32_t m : t.members[p])
      if (m < selected.size() && selected[m] != points[p]) selected[m] = points[p], changed = true;
  return changed;
}

}  // namespace

bool growSelection(const Topology& t, std::vector<char>& selected) {
  const std::vector<char> was = pointsOf(t, selected);
  std::vector<char> grown = was;
  for (size_t p = 0; p < was.size(); ++p)
    if (was[p])
      for (uint32_t n : t.neighbours[p]) grown[n] = 1;
  return setFromPoints(t, grown, selected);
}

bool shrinkSelection(const Topology& t, std::vector<char>& selected) {
  const std::vector<char> was = pointsOf(t, selected);
  std::vector<char> shrunk = was;
  for (size_t p = 0; p < was.size(); ++p)
    if (was[p] && std::any_of(t.neighbours[p].begin(), t.neighbours[p].end(), [&](uint32_t n) { return !was[n]; }))
      shrunk[p] = 0;
  return setFromPoints(t, shrunk, selected);
}

std::vector<char> selectByInfluence(const Primitive& prim, uint16_t joint, float threshold) {
  std::vector<char> selected(prim.vertexCount(), 0);
  for (size_t v = 0; v < prim.vertexCount(); ++v) selected[v] = weightOf(read(prim, static_cast<uint32_t>(v)), joint) > threshold;
  return selected;
}

std::vector<InfluenceSummary> summarizeInfluences(const Primitive& prim, const std::vector<char>& selected) {
  struct Sum {
    double total = 0;
    float min = 1e30f, max = -1e30f;
    size_t seen = 0;
  };
  std::map<uint16_t, Sum> sums;
  size_t count = 0;
  for (size_t v = 0; v < selected.size() && v < prim.vertexCount(); ++v) {
    if (!selected[v]) continue;
    ++count;
    for (const Influence& in : read(prim, static_cast<uint32_t>(v))) {
      Sum& s = sums[in.joint];
      s.total += in.weight;
      s.min = std::min(s.min, in.weight);
      s.max = std::max(s.max, in.weight);
      ++s.seen;
    }
  }
  std::vector<InfluenceSummary> out;
  for (const auto& [joint, s] : sums)
    // A vertex without the joint weighs 0 for it: the range starts at 0 unless every one has it.
    out.push_back({joint, static_cast<float>(s.total / static_cast<double>(count)), s.seen < count ? 0.0f : s.min, s.max});
  std::sort(out.begin(), out.end(), [](const InfluenceSummary& a, const InfluenceSummary& b) { return a.average > b.average; });
  return out;
}

}  // namespace skin::paint
