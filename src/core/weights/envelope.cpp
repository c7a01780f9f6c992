#include "core/weights/envelope.h"

#include <algorithm>

#include "core/skinning/skin_model.h"

namespace skin::weights {

void keepLargest(paint::Influences& list, int k) {
  std::sort(list.begin(), list.end(), [](const paint::Influence& a, const paint::Influence& b) {
    return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
  });
  list.erase(std::remove_if(list.begin(), list.end(), [](const paint::Influence& i) { return !(i.weight > 0.0f); }),
             list.end());
  if (k > 0 && static_cast<int>(list.size()) > k) list.resize(k);
  float sum = 0;
  for (const auto& i : list) sum += i.weight;
  if (sum > 0)
    for (auto& i : list) i.weight /= sum;
}

std::vector<Envelope> defaultEnvelopes(const std::vector<Bone>& bones, const std::vector<glm::vec3>& positions) {
  std::vector<float> nearest;
  nearest.reserve(positions.size());
  for (const auto& p : positions) {
    float best = 1e30f;
    for (const auto& b : bones) best = std::min(best, distanceToBone(b, p));
    nearest.push_back(best);
  }
  float inner = 0;
  if (!nearest.empty()) {
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    inner = nearest[nearest.size() / 2];
  }
  inner = std::max(inner, 1e-6f);
  return std::vector<Envelope>(bones.size(), Envelope{inner, 2.5f * inner});
}

std::vector<Envelope> skinDefaultEnvelopes(const Model& model, int skin, const std::vector<Bone>& bones) {
  std::vector<glm::vec3> all;
  for (const auto& [mesh, primitive] : skinnedPrimitives(model, skin)) {
    const auto& p = model.meshes[mesh].primitives[primitive].positions;
    all.insert(all.end(), p.begin(), p.end());
  }
  return defaultEnvelopes(bones, all);
}

WeightResult envelopeWeights(const std::vector<Bone>& bones, const std::vector<Envelope>& env,
                             const std::vector<glm::vec3>& positions, int maxInfluences) {
  WeightResult r;
  r.weights.resize(positions.size());
  for (size_t v = 0; v < positions.size(); ++v) {
    paint::Influences& list = r.weights[v];
    int nearest = 0;
    float nearestD = 1e30f;
    for (size_t b = 0; b < bones.size(); ++b) {
      const float d = distanceToBone(bones[b], positions[v]);
      if (d < nearestD) {
        nearestD = d;
        nearest = static_cast<int>(b);
      }
      const float in = env[b].inner, out = std::max(env[b].outer, env[b].inner + 1e-9f);
      float w = d <= in ? 1.0f : d >= out ? 0.0f : 1.0f - (d - in) / (out - in);
      w = w * w * (3.0f - 2.0f * w);  // smooth decay
      if (w > 0) list.push_back({static_cast<uint16_t>(bones[b].joint), w});
    }
    if (list.empty() && !bones.empty()) {
      list.push_back({static_cast<uint16_t>(bones[nearest].joint), 1.0f});
      ++r.fallbackVertices;
    }
    keepLargest(list, maxInfluences);
  }
  if (r.fallbackVertices)
    r.notes.push_back(std::to_string(r.fallbackVertices) + " vertices outside every envelope took their nearest bone");
  return r;
}

}  // namespace skin::weights
