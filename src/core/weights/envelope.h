#pragma once
// Envelope weights: per bone an inner and an outer radius (capsules around the segment);
// influence 1 inside the inner capsule, 0 outside the outer, smoothstep between, normalised over
// the bones. A vertex no envelope reaches takes its nearest bone, and is counted.
#include <vector>

#include "core/paint/influences.h"
#include "core/weights/bones.h"

namespace skin::weights {

struct Envelope {
  float inner = 0, outer = 0;
};

// Defaults from the mesh: inner = the median distance of the vertices to their nearest bone,
// outer = 2.5 x inner (every bone the same; the viewer lets the user change each).
std::vector<Envelope> defaultEnvelopes(const std::vector<Bone>& bones, const std::vector<glm::vec3>& positions);

// The defaults for a skin: from the bind-space positions of every primitive it deforms (each
// once), so that one character's parts share one set of radii and the command line and the
// viewer compute the same weights.
std::vector<Envelope> skinDefaultEnvelopes(const Model& model, int skin, const std::vector<Bone>& bones);

struct WeightResult {
  std::vector<paint::Influences> weights;  // per vertex, largest first, summing to 1
  size_t fallbackVertices = 0;             // took the nearest bone (nothing else reached them)
  std::vector<std::string> notes;          // what happened, for the terminal and the panel
};

WeightResult envelopeWeights(const std::vector<Bone>& bones, const std::vector<Envelope>& envelopes,
                             const std::vector<glm::vec3>& positions, int maxInfluences);

// Keeps the K largest and renormalises; shared by every method.
void keepLargest(paint::Influences& list, int k);

}  // namespace skin::weights
