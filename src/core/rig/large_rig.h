#pragma once
// A character-like rig of any size, for measuring how each interactive operation grows with the
// mesh (bench/skinlab_scale_bench, `skinlab make-rigs --large N`). Generated, never committed:
// a million-vertex file is tens of megabytes.
#include <cstddef>

#include "core/model.h"

namespace skin {

struct LargeRigShape {
  static constexpr int kJoints = 50;          // Root, spine, neck and head, arms with hands and fingers, legs with toes
  static constexpr float kHeight = 1.86f;     // model units (metres), standing on y = 0, facing +z
  static constexpr float kDuration = 2.0f;    // the `walk` clip: one step cycle
  static constexpr size_t kMinVertices = 2000;  // below this the parts' minimum ring sizes decide the count
};

// A standing figure of about `vertices` vertices (within a few percent above kMinVertices): a
// torso, a neck with a head, two arms ending in hands with a thumb and three fingers, two legs
// with feet. Each body part is a closed tube of rings along its bone chain (domed ends, parts
// overlap where they meet the torso), so the whole mesh is closed and enclosedVolume means
// something. Vertices run ring after ring along each part, as exporters order them. One skin
// of LargeRigShape::kJoints joints whose rest rotations are identity; 4 influences per vertex,
// Gaussian in the distance to each bone of the part (the 4 largest kept, normalised); area
// weighted normals; one animation `walk` (LINEAR rotations every 1/16 s: legs and arms swing,
// knees and elbows bend, the spine twists, the hips bob). Pure and deterministic.
Model makeLargeRig(size_t vertices);

}  // namespace skin
