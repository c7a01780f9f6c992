#pragma once
// The quadratic programme behind bounded biharmonic weights (bbw.h), built once for every bone:
// the bilaplacian energy Q = L M^-1 L on the welded surface, each bone's handle points, and the
// points on islands no handle reaches (held at 0 and weighted by the nearest bone instead).
// Separate from the solve so that tests can check the solver's answers against the KKT
// conditions of exactly the programme bbwWeights solves.
#include <string>
#include <vector>

#include <Eigen/Sparse>

#include "core/mesh/surface.h"
#include "core/weights/box_qp.h"
#include "core/weights/heat.h"

namespace skin::weights {

struct BbwProblem {
  WeldedSurface surface;
  Eigen::SparseMatrix<double> Q;  // #points x #points, symmetric positive definite (regularised)
  std::vector<int> handleOf;      // per point: the bone it is a handle of, or -1
  std::vector<char> fallback;     // per point: on an island without a handle
  size_t islands = 0, fallbackIslands = 0;
  std::vector<std::string> notes;

  // Held for every bone: the handles and the fallback islands.
  std::vector<char> held() const;
  // Bone b's held values: 1 on its own handles, 0 on every other held point.
  Eigen::VectorXd heldValues(size_t bone) const;
};

BbwProblem bbwProblem(const Primitive& prim, const std::vector<Bone>& bones);

// Where the unconstrained minimiser is above this, a bone's active set starts free.
inline constexpr double kBbwFreeAbove = 1e-3;

// One bone's bounded minimiser, as bbwWeights computes it: warm-started from the unconstrained
// minimiser (the shared factorisation in `qp`, built over problem.Q and problem.held()).
BoxQpSolution bbwBoneSolution(const BbwProblem& problem, const BoxQp& qp, size_t bone,
                              const std::function<bool()>& keepGoing = {});
// The same from a given start: the bone's unconstrained minimiser, computed beforehand
// (bbwWeights computes every bone's first to order them by cost).
BoxQpSolution bbwBoneSolution(const BbwProblem& problem, const BoxQp& qp, size_t bone, const Eigen::VectorXd& start,
                              const std::function<bool()>& keepGoing = {});
// The unconstrained minimiser bone b's active set starts from.
Eigen::VectorXd bbwBoneStart(const BbwProblem& problem, const BoxQp& qp, size_t bone);

}  // namespace skin::weights
