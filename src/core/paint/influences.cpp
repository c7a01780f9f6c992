#include "core/paint/influences.h"

#include <algorithm>
#include <numeric>

namespace skin::paint {
namespace {

void sortLargestFirst(Influences& list) {
  // Insertion sort: a vertex has a handful of influences, and std::stable_sort would allocate a
  // buffer for every one of a dab's vertices. The order is total (weight, then joint), so any
  // correct sort gives the same list.
  auto before = [](const Influence& a, const Influence& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
  };
  for (size_t i = 1; i < list.size(); ++i)
    for (size_t j = i; j > 0 && before(list[j], list[j - 1]); --j) std::swap(list[j], list[j - 1]);
}

bool isLocked(const Rules& r, uint16_t joint) { return r.locked.count(joint) > 0; }

// Scales the unlocked entries other than `except` so that they sum to `target`.
void scaleUnlocked(Influences& list, const Rules& rules, float target, int except) {
  float current = 0;
  for (const auto& in : list)
    if (in.joint != except && !isLocked(rules, in.joint)) current += in.weight;
  if (current <= 0) return;
  const float f = std::max(target, 0.0f) / current;
  for (auto& in : list)
    if (in.joint != except && !isLocked(rules, in.joint)) in.weight *= f;
}

void dropZeros(Influences& list) {
  list.erase(std::remove_if(list.begin(), list.end(), [](const Influence& i) { return !(i.weight > 0.0f); }),
             list.end());
}

}  // namespace

Influences read(const Primitive& prim, size_t v) {
  Influences out;
  const int k = prim.influences;
  out.reserve(k);  // one allocation, not one per growth
  for (int s = 0; s < k; ++s) {
    const uint16_t j = prim.joints[v * k + s];
    const float w = prim.weights[v * k + s];
    if (j == kFollowRoot || !(w > 0.0f)) continue;
    // A file may name one joint in two slots: one influence.
    auto it = std::find_if(out.begin(), out.end(), [&](const Influence& i) { return i.joint == j; });
    if (it != out.end()) it->weight += w;
    else out.push_back({j, w});
  }
  sortLargestFirst(out);
  return out;
}

void growSlots(Primitive& prim, int slots) {
  slots = (slots + 3) / 4 * 4;
  if (slots <= prim.influences) return;
  const int k = prim.influences;
  const size_t n = prim.vertexCount();
  std::vector<uint16_t> j(n * slots, 0);
  std::vector<float> w(n * slots, 0.0f);
  for (size_t v = 0; v < n; ++v)
    for (int s = 0; s < k; ++s) {
      j[v * slots + s] = prim.joints[v * k + s];
      w[v * slots + s] = prim.weights[v * k + s];
    }
  prim.joints = std::move(j);
  prim.weights = std::move(w);
  prim.influences = slots;
}

void write(Primitive& prim, size_t v, Influences list) {
  dropZeros(list);
  sortLargestFirst(list);
  if (static_cast<int>(list.size()) > prim.influences) growSlots(prim, static_cast<int>(list.size()));
  const int k = prim.influences;
  for (int s = 0; s < k; ++s) {
    prim.joints[v * k + s] = 0;
    prim.weights[v * k + s] = 0.0f;
  }
  if (list.empty()) {  // nothing left: the vertex follows the skeleton root, as on import
    prim.joints[v * k] = kFollowRoot;
    prim.weights[v * k] = 1.0f;
    return;
  }
  for (size_t s = 0; s < list.size(); ++s) {
    prim.joints[v * k + s] = list[s].joint;
    prim.weights[v * k + s] = list[s].weight;
  }
}

float weightOf(const Influences& list, uint16_t joint) {
  for (const auto& i : list)
    if (i.joint == joint) return i.weight;
  return 0.0f;
}

float sum(const Influences& list) {
  return std::accumulate(list.begin(), list.end(), 0.0f, [](float a, const Influence& i) { return a + i.weight; });
}

void setWeight(Influences& list, uint16_t joint, float weight, const Rules& rules) {
  if (isLocked(rules, joint)) return;
  weight = std::clamp(weight, 0.0f, 1.0f);
  auto it = std::find_if(list.begin(), list.end(), [&](const Influence& i) { return i.joint == joint; });
  // Taking away a joint a vertex does not have changes nothing (an unweighted vertex stays so).
  if (it == list.end() && weight <= 0.0f) return;
  if (it == list.end()) {
    list.push_back({joint, 0.0f});
    it = list.end() - 1;
  }
  if (rules.autoNormalize) {
    float locked = 0, others = 0;
    for (const auto& in : list) {
      if (in.joint == joint) continue;
      if (isLocked(rules, in.joint)) locked += in.weight;
      else others += in.weight;
    }
    weight = std::min(weight, std::max(1.0f - locked, 0.0f));
    if (others <= 0.0f) weight = std::max(1.0f - locked, 0.0f);  // nobody to take the rest
    it->weight = weight;
    scaleUnlocked(list, rules, 1.0f - locked - weight, joint);
  } else {
    it->weight = weight;
  }
  dropZeros(list);
  if (rules.maxInfluences > 0 && static_cast<int>(list.size()) > rules.maxInfluences) {
    // The joint being painted is never the one pruned (the brush's rim would do nothing).
    Rules keep = rules;
    keep.locked.insert(joint);
    limit(list, rules.maxInfluences, keep);
  }
  sortLargestFirst(list);
}

void normalize(Influences& list, const Rules& rules) {
  float locked = 0;
  for (const auto& in : list)
    if (isLocked(rules, in.joint)) locked += in.weight;
  scaleUnlocked(list, rules, 1.0f - locked, -1);
}

void limit(Influences& list, int k, const Rules& rules) {
  if (static_cast<int>(list.size()) <= k) return;
  float before = 0;
  for (const auto& in : list)
    if (!isLocked(rules, in.joint)) before += in.weight;
  // Locked first (they stay), then the unlocked by weight.
  std::stable_sort(list.begin(), list.end(), [&](const Influence& a, const Influence& b) {
    const bool la = isLocked(rules, a.joint), lb = isLocked(rules, b.joint);
    if (la != lb) return la;
    return a.weight > b.weight;
  });
  size_t keep = std::max<size_t>(k, std::count_if(list.begin(), list.end(), [&](const Influence& i) {
                                      return isLocked(rules, i.joint);
                                    }));
  list.resize(std::min(keep, list.size()));
  scaleUnlocked(list, rules, before, -1);
  sortLargestFirst(list);
}

void prune(Influences& list, float threshold, const Rules& rules) {
  float before = 0;
  for (const auto& in : list)
    if (!isLocked(rules, in.joint)) before += in.weight;
  Influences kept;
  for (const auto& in : list)
    if (isLocked(rules, in.joint) || in.weight >= threshold) kept.push_back(in);
  // Pruning everything unlocked would leave the vertex without weight: keep its largest.
  const bool anyUnlocked = std::any_of(kept.begin(), kept.end(), [&](const Influence& i) { return !isLocked(rules, i.joint); });
  if (!anyUnlocked) {
    const Influence* largest = nullptr;
    for (const auto& in : list)
      if (!isLocked(rules, in.joint) && (!largest || in.weight > largest->weight)) largest = &in;
    if (largest) kept.push_back(*largest);
  }
  list = std::move(kept);
  scaleUnlocked(list, rules, before, -1);
  sortLargestFirst(list);
}

}  // namespace skin::paint
