#pragma once
// Bone heat weights (Baran and Popovic 2007, "Automatic rigging and animation of 3D
// characters"): for each bone i solve (-Delta + H) w_i = H p_i on the surface, with Delta the
// cotangent Laplacian (area-normalised), H_jj = 1 / d_j^2 where d_j is the distance from point j
// to the nearest bone it can see (a segment test against the mesh), and p_i(j) = 1 where that
// bone is i. One sparse Cholesky factorisation (Eigen's SimplicialLDLT) serves every bone.
//
// Real meshes are messy: the solve runs on points welded by position (seams), skips degenerate
// triangles, and every island (connected part) where no point sees a bone is weighted by the
// nearest bone ignoring visibility instead, and named in the notes; no vertex is left without
// weights, and nothing fails silently.
#include <functional>

#include "core/weights/envelope.h"

namespace skin::weights {

// progress(share done, 0..1) returns false to cancel; the result then says so in its notes
// and `cancelled` is set.
using Progress = std::function<bool(float)>;

struct HeatResult : WeightResult {
  bool cancelled = false;
  size_t islands = 0, fallbackIslands = 0;
  size_t hiddenPoints = 0;  // points that see no bone (their heat comes from neighbours)
};

HeatResult heatWeights(const Primitive& prim, const std::vector<Bone>& bones, int maxInfluences,
                       const Progress& progress = {});

}  // namespace skin::weights
