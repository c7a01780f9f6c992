#include "core/paint/mesh_ops.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace skin::paint {
namespace {

template <class F>
std::vector<VertexChange> perVertex(const Primitive& prim, F&& change) {
  std::vector<VertexChange> out;
  if (prim.influences == 0) return out;
  for (uint32_t v = 0; v < prim.vertexCount(); ++v) {
    VertexChange c;
    c.vertex = v;
    c.before = read(prim, v);
    c.after = c.before;
    change(c.after);
    if (c.after != c.before) out.push_back(std::move(c));
  }
  return out;
}

}  // namespace

std::vector<VertexChange> normalizeAll(const Primitive& prim, const Rules& rules) {
  return perVertex(prim, [&](Influences& l) { normalize(l, rules); });
}

std::vector<VertexChange> pruneAll(const Primitive& prim, float threshold, const Rules& rules) {
  return perVertex(prim, [&](Influences& l) { prune(l, threshold, rules); });
}

std::vector<VertexChange> limitAll(const Primitive& prim, int k, const Rules& rules) {
  return perVertex(prim, [&](Influences& l) { limit(l, k, rules); });
}

std::vector<VertexChange> smoothAll(const Parts& parts, const Topology& t, int iterations, const Rules& rules) {
  if (!parts.weighted()) return {};
  // The weight fields per welded point, as sparse maps joint -> weight.
  std::vector<std::map<uint16_t, float>> field(t.points());
  for (uint32_t p = 0; p < t.points(); ++p)
    for (const auto& in : parts.read(t.members[p][0])) field[p][in.joint] = in.weight;
  for (int it = 0; it < iterations; ++it) {
    auto next = field;
    for (uint32_t p = 0; p < t.points(); ++p) {
      const auto& nb = t.neighbours[p];
      if (nb.empty()) continue;
      std::map<uint16_t, float> avg;
      for (uint32_t q : nb)
        for (const auto& [j, w] : field[q]) avg[j] += w / static_cast<float>(nb.size());
      for (auto& [j, w] : next[p]) w *= 0.5f;
      for (const auto& [j, w] : avg) next[p][j] += 0.5f * w;
      // Locked joints keep their weights.
      for (uint16_t j : rules.locked) {
        auto before = field[p].find(j);
        if (before != field[p].end()) next[p][j] = before->second;
        else next[p].erase(j);
      }
    }
    field = std::move(next);
  }
  std::vector<VertexChange> out;
  for (uint32_t p = 0; p < t.points(); ++p) {
    Influences after;
    for (const auto& [j, w] : field[p])
      if (w > 1e-6f) after.push_back({j, w});
    normalize(after, rules);
    if (rules.maxInfluences > 0) limit(after, rules.maxInfluences, rules);
    for (uint32_t v : t.members[p]) {
      VertexChange c;
      c.vertex = v;
      c.before = parts.read(v);
      c.after = after;
      std::sort(c.after.begin(), c.after.end(), [](const Influence& x, const Influence& y) {
        return x.weight != y.weight ? x.weight > y.weight : x.joint < y.joint;
      });
      if (c.after != c.before) out.push_back(std::move(c));
    }
  }
  return out;
}

std::vector<VertexChange> floodFill(const Parts& parts, const Topology& t, const std::vector<uint32_t>& points,
                                    uint16_t joint, float value, const Rules& rules) {
  std::vector<VertexChange> out;
  if (!parts.weighted()) return out;
  auto fill = [&](uint32_t v) {
    VertexChange c;
    c.vertex = v;
    c.before = parts.read(v);
    c.after = c.before;
    setWeight(c.after, joint, value, rules);
    if (c.after != c.before) out.push_back(std::move(c));
  };
  if (points.empty()) {
    for (uint32_t v = 0; v < parts.vertexCount(); ++v) fill(v);
  } else {
    for (uint32_t p : points)
      for (uint32_t v : t.members[p]) fill(v);
  }
  return out;
}

void mergeChanges(std::vector<VertexChange>& into, const std::vector<VertexChange>& later) {
  std::unordered_map<uint32_t, size_t> at;
  for (size_t i = 0; i < into.size(); ++i) at[into[i].vertex] = i;
  for (const auto& c : later) {
    auto it = at.find(c.vertex);
    if (it == at.end()) {
      at[c.vertex] = into.size();
      into.push_back(c);
    } else {
      into[it->second].after = c.after;
    }
  }
  // A vertex painted and then painted back is no change at all.
  into.erase(std::remove_if(into.begin(), into.end(), [](const VertexChange& c) { return c.after == c.before; }),
             into.end());
}

void StrokeChanges::merge(std::vector<VertexChange>&& later) {
  uint32_t top = 0;
  for (const auto& c : later) top = std::max(top, c.vertex);
  if (!later.empty() && top >= at_.size()) at_.resize(size_t(top) + 1, 0);
  for (auto& c : later) {
    uint32_t& at = at_[c.vertex];
    if (at == 0) {
      changes_.push_back(std::move(c));
      at = static_cast<uint32_t>(changes_.size());
    } else {
      changes_[at - 1].after = std::move(c.after);
    }
  }
}

void StrokeChanges::clear() {
  for (const auto& c : changes_) at_[c.vertex] = 0;
  changes_.clear();
}

std::vector<VertexChange> StrokeChanges::take() {
  for (const auto& c : changes_) at_[c.vertex] = 0;
  std::vector<VertexChange> out = std::move(changes_);
  changes_.clear();
  // A vertex painted and then painted back is no change at all.
  out.erase(std::remove_if(out.begin(), out.end(), [](const VertexChange& c) { return c.after == c.before; }), out.end());
  return out;
}

}  // namespace skin::paint
