#pragma once
// Bounded biharmonic weights (Jacobson, Baran, Popovic and Sorkine 2011), on the surface mesh:
// for each bone i, minimise the Laplacian energy w^T (L M^-1 L) w subject to 0 <= w <= 1, w = 1
// on the bone's handle vertices and 0 on every other bone's. Each weight is solved on its own
// and the results normalised, which is how the paper's implementation meets partition of unity
// (Section 4): non-negative values in [0, 1] stay in [0, 1] when divided by their sum.
//
// The bounds are met by a primal active-set method over a sparse Cholesky factorisation: solve
// on the free variables, pin the ones that leave [0, 1] at the bound they crossed, release a
// pinned one whose Lagrange multiplier has the wrong sign, until neither happens. Nothing is
// clamped afterwards.
//
// Handles: on a surface no vertex lies on a bone (bones are inside), so a bone's handles are the
// vertices nearest to it along its middle (projection within [0.15, 0.85] of its length, and at
// most 1.15 times the smallest such distance); a bone with none takes its single nearest vertex.
#include "core/weights/heat.h"

namespace skin::weights {

struct BbwResult : HeatResult {
  int activeSetIterations = 0;  // the most any bone needed
  float worstBoundViolation = 0;  // of the solver's output before normalising (should be ~0)
};

BbwResult bbwWeights(const Primitive& prim, const std::vector<Bone>& bones, int maxInfluences,
                     const Progress& progress = {});

}  // namespace skin::weights
