#pragma once
// Bounded biharmonic weights (Jacobson, Baran, Popovic and Sorkine 2011), on the surface mesh:
// for each bone i, minimise the Laplacian energy w^T (L M^-1 L) w subject to 0 <= w <= 1, w = 1
// on the bone's handle vertices and 0 on every other bone's. Each weight is solved on its own
// and the results normalised, which is how the paper's implementation meets partition of unity
// (Section 4): non-negative values in [0, 1] stay in [0, 1] when divided by their sum.
//
// The bounds are met by an active-set method (box_qp.h): one sparse factorisation of the energy
// on the points no handle holds gives every bone's unconstrained minimiser; each bone then starts
// with the points where that is above 1e-3 free and the rest pinned at a bound, and solves on
// its free set only (small: a bone's weight is 0 over most of a character), pinning what leaves
// [0, 1] and releasing what has the wrong multiplier sign, until neither happens. Nothing is
// clamped afterwards. Bones are solved on every hardware thread, the largest starting free set
// first (the costliest bones, so that no core is left finishing one alone). The problem itself is
// bbw_problem.h.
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
