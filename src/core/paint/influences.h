#pragma once
// One vertex's influences as a short list of (joint, weight), read from and written back to a
// primitive's fixed slots (`influences` per vertex, 4 per JOINTS_n/WEIGHTS_n set). Painting
// works on these lists; the slot layout grows (to 8, or more when asked) only when a vertex
// needs it. The kFollowRoot marker of an unweighted vertex is not an influence: painting any
// joint on such a vertex replaces it.
#include <cstdint>
#include <set>
#include <utility>
#include <vector>

#include "core/model.h"
#include "core/util/small_vector.h"

namespace skin::paint {

struct Influence {
  uint16_t joint = 0;  // index into the skin's joints
  float weight = 0;
  bool operator==(const Influence&) const = default;
};
// Inline up to 8 (the most the viewer's limit allows): a dab copies thousands of these lists.
using Influences = SmallVector<Influence, 8>;

// The vertex's non-zero influences, largest first (kFollowRoot left out).
Influences read(const Primitive& prim, size_t vertex);
// Writes the list back (zeros dropped; an empty list marks the vertex to follow the root),
// growing the slots to a multiple of 4 when the list is longer than they are.
void write(Primitive& prim, size_t vertex, Influences list);
// Grows every vertex's slots to `slots` (a multiple of 4), keeping their values.
void growSlots(Primitive& prim, int slots);

float weightOf(const Influences& list, uint16_t joint);

// What painting must respect.
struct Rules {
  bool autoNormalize = true;     // the other unlocked joints scale so the sum stays 1
  std::set<uint16_t> locked;     // joints whose weights never change
  int maxInfluences = 8;         // the smallest unlocked ones beyond this are pruned
};

// Sets `joint`'s weight on the list to `weight` (clamped to [0, 1]) under the rules. With
// auto-normalize the other unlocked joints take up the rest in proportion; when there are none
// to take it, the joint keeps what the locked joints leave (1 - locked), as Blender does.
// A locked `joint` is left unchanged.
void setWeight(Influences& list, uint16_t joint, float weight, const Rules& rules);
// Scales the unlocked weights so everything sums to 1 (nothing to scale: unchanged).
void normalize(Influences& list, const Rules& rules);
// Keeps at most `k` influences: locked ones always stay, the smallest unlocked go, and the
// unlocked rest is renormalised to keep the sum.
void limit(Influences& list, int k, const Rules& rules);
// Drops unlocked influences below `threshold`, renormalising the unlocked rest.
void prune(Influences& list, float threshold, const Rules& rules);
// Sums of weights (1 for a normalised vertex).
float sum(const Influences& list);

}  // namespace skin::paint
