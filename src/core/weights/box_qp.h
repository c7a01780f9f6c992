#pragma once
// Minimising a convex quadratic 1/2 x^T Q x over the box 0 <= x <= 1 with some variables held at
// given values: the problem bounded biharmonic weights solves once per bone (bbw.h). Every bone
// shares Q and the set of held variables (every bone's handles are held for every bone, only
// the values differ), so the solver is built once and solves any number of problems:
//
// - `unconstrained`: the minimiser without the box, from one sparse factorisation of Q on the
//   variables not held, shared by every solve (a back substitution each, safe to run on several
//   threads at once);
// - `solve`: the bounded minimiser by an active-set method warm-started from a guess. The guess
//   (usually the unconstrained minimiser) names the variables that start free: those above
//   `freeAbove` and below 1; the rest start at the bound nearest them. Each iteration solves on
//   the free variables only (a factorisation of Q restricted to them, small when the weight's
//   support is: a bone's weight is 0 over most of a character), then in one primal-dual step
//   pins the free ones that left [0, 1] at the bound they crossed and releases pinned ones
//   whose Lagrange multiplier (the gradient there) has the wrong sign, until neither happens:
//   the KKT conditions then hold. Late iterations change a few variables of thousands: while
//   at most 32 differ from the last factored free set, an iteration solves through that
//   factorisation and a small dense Schur complement instead (a back substitution per changed
//   variable, about 1/30 of a factorisation each); the last iteration always factors its own
//   free set, so the answer is what a factorisation per iteration gives. That step can cycle (two of BrainStem's parts): after 100
//   iterations releases wait until nothing is left to pin and free only the worst variable.
//   The answer is exactly in the box: the only values set by
//   hand are the pinned ones, which are the bounds themselves.
//
// The sign test allows a gradient of `tolerance` x Q_ii: releasing such a variable alone would
// move it by less than `tolerance`, about one float ulp of a weight near 1 (bbw.h keeps only
// weights above 1e-4). Smaller tolerances let the support creep out by a few points per
// iteration for changes nothing can show: with 1e-9 the 67-joint humanoid benchmark needs 1593
// iterations over all bones against 1058 with 1e-7, CesiumMan 359 against 244, for weights that
// differ by at most 3e-5.
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Sparse>

namespace skin::weights {

struct BoxQpSolution {
  Eigen::VectorXd x;         // every variable; the held ones at their values
  int iterations = 0;        // solves on the free set
  int updates = 0;           // of them, solved through an earlier factorisation and a correction
  bool converged = false;    // the KKT conditions hold (false: the iteration limit, cancelled or a failed factorisation)
  bool cancelled = false;    // keepGoing said stop
  bool failed = false;       // a factorisation failed
};

inline constexpr double kReleaseTolerance = 1e-7;

class BoxQp {
 public:
  // `q`: symmetric positive definite on the variables not held (n x n, both triangles stored).
  // held[i] != 0: variable i takes the value a solve is given.
  BoxQp(Eigen::SparseMatrix<double> q, std::vector<char> held);
  ~BoxQp();
  BoxQp(const BoxQp&) = delete;
  BoxQp& operator=(const BoxQp&) = delete;

  // False when Q on the free variables could not be factored (then unconstrained returns the
  // held values and 0 elsewhere).
  bool factored() const;
  const Eigen::SparseMatrix<double>& q() const { return q_; }

  // The minimiser without bounds, given the held values (`values`: n entries, read where held).
  Eigen::VectorXd unconstrained(const Eigen::VectorXd& values) const;

  // The bounded minimiser, warm-started from `guess` (n entries, read where not held).
  // keepGoing is asked between iterations; false stops (cancelled).
  BoxQpSolution solve(const Eigen::VectorXd& values, const Eigen::VectorXd& guess, double freeAbove = 1e-3,
                      const std::function<bool()>& keepGoing = {}, int maxIterations = 500,
                      double tolerance = kReleaseTolerance) const;

 private:
  struct Factor;
  Eigen::SparseMatrix<double> q_;
  std::vector<char> held_;
  std::vector<int> slot_;  // per variable: its index among the free ones, -1 when held
  int freeCount_ = 0;
  Eigen::VectorXd diag_;  // |Q_ii| (1 where 0)
  std::vector<int> elimination_;  // the variables not held, in the shared factorisation's order
  std::vector<int> rank_;         // per variable: its place in elimination_ (-1 when held)
  std::unique_ptr<Factor> factor_;
};

}  // namespace skin::weights
