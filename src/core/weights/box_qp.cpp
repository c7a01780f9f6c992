#include "core/weights/box_qp.h"

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <Eigen/Dense>

namespace skin::weights {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

enum State : char { kFree = 0, kHeld = 1, kLower = 2, kUpper = 3 };

// Primal-dual steps before the cautious rule takes over (the most any bone of the humanoid
// benchmark, Godette, Lumberjack or CesiumMan needs is 85; most need under 30).
constexpr int kCarefulAfter = 100;

// The most changed variables an iteration solves through the last factorisation (each costs a
// back substitution, a factorisation about 30 of them on the humanoid's bones).
// Measured on the humanoid benchmark, one core: 5.2 s for every bone with a factorisation per
// iteration, 3.7-4.1 s with up to 32 (16: 3.7, 64: 4.1).
constexpr int kMaxUpdate = 32;

// y += x_j * Q(:, j) for every j with x_j != 0 listed in `support`: Q x when x is sparse, at the
// cost of the columns it touches rather than of the whole matrix.
void addColumns(const SpMat& q, const Eigen::VectorXd& x, const std::vector<int>& support, Eigen::VectorXd& y) {
  for (int j : support) {
    const double xj = x[j];
    if (xj == 0.0) continue;
    for (SpMat::InnerIterator it(q, j); it; ++it) y[it.row()] += it.value() * xj;
  }
}

// Solves a x = b by a sparse LDL^T factorisation (of a's lower triangle), in the given order (`inOrder`: a was built in
// a good elimination order already) or one AMD chooses. False when it cannot be factored.
bool solveSparse(const SpMat& a, const Eigen::VectorXd& b, bool inOrder, Eigen::VectorXd& x) {
  if (inOrder) {
    const Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt(a);
    if (ldlt.info() != Eigen::Success) return false;
    x = ldlt.solve(b);
  } else {
    const Eigen::SimplicialLDLT<SpMat> ldlt(a);
    if (ldlt.info() != Eigen::Success) return false;
    x = ldlt.solve(b);
  }
  return true;
}

}  // namespace

struct BoxQp::Factor {
  Eigen::SimplicialLDLT<SpMat> ldlt;
};

BoxQp::BoxQp(SpMat q, std::vector<char> held) : q_(std::move(q)), held_(std::move(held)) {
  const int n = static_cast<int>(q_.rows());
  held_.resize(n, 0);
  slot_.assign(n, -1);
  for (int i = 0; i < n; ++i)
    if (!held_[i]) slot_[i] = freeCount_++;
  diag_.resize(n);
  for (int i = 0; i < n; ++i) {
    const double d = std::abs(q_.coeff(i, i));
    diag_[i] = d > 0 && std::isfinite(d) ? d : 1.0;
  }
  factor_ = std::make_unique<Factor>();
  if (freeCount_ == 0) return;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(q_.nonZeros());
  for (int k = 0; k < q_.outerSize(); ++k)
    for (SpMat::InnerIterator it(q_, k); it; ++it)
      if (slot_[it.row()] >= 0 && slot_[it.col()] >= 0) t.emplace_back(slot_[it.row()], slot_[it.col()], it.value());
  SpMat qff(freeCount_, freeCount_);
  qff.setFromTriplets(t.begin(), t.end());
  factor_->ldlt.compute(qff);
  // Every later solve is on a subset of these variables: eliminating them in the order the
  // shared factorisation chose (AMD over the whole surface) keeps their fill no larger than
  // its, and spares each iteration an ordering of its own.
  elimination_.clear();
  if (factor_->ldlt.info() == Eigen::Success) {
    const auto& perm = factor_->ldlt.permutationP().indices();  // free slot -> its place in the order
    std::vector<int> byPlace(freeCount_);
    for (int i = 0; i < n; ++i)
      if (slot_[i] >= 0) byPlace[perm[slot_[i]]] = i;
    elimination_ = std::move(byPlace);
    rank_.assign(n, -1);
    for (int k = 0; k < freeCount_; ++k) rank_[elimination_[k]] = k;
  }
}

BoxQp::~BoxQp() = default;

bool BoxQp::factored() const { return freeCount_ == 0 || factor_->ldlt.info() == Eigen::Success; }

Eigen::VectorXd BoxQp::unconstrained(const Eigen::VectorXd& values) const {
  const int n = static_cast<int>(q_.rows());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<int> heldNonZero;
  for (int i = 0; i < n; ++i)
    if (held_[i] && values[i] != 0.0) {
      x[i] = values[i];
      heldNonZero.push_back(i);
    }
  if (freeCount_ == 0 || !factored()) return x;
  // Q_ff x_f = -Q_fh x_h.
  Eigen::VectorXd qx = Eigen::VectorXd::Zero(n);
  addColumns(q_, x, heldNonZero, qx);
  Eigen::VectorXd rhs(freeCount_);
  for (int i = 0; i < n; ++i)
    if (slot_[i] >= 0) rhs[slot_[i]] = -qx[i];
  const Eigen::VectorXd xf = factor_->ldlt.solve(rhs);
  for (int i = 0; i < n; ++i)
    if (slot_[i] >= 0) x[i] = xf[slot_[i]];
  return x;
}

BoxQpSolution BoxQp::solve(const Eigen::VectorXd& values, const Eigen::VectorXd& guess, double freeAbove,
                           const std::function<bool()>& keepGoing, int maxIterations, double tolerance) const {
  const int n = static_cast<int>(q_.rows());
  BoxQpSolution s;
  Eigen::VectorXd& x = s.x;
  x = Eigen::VectorXd::Zero(n);
  // Every list below is kept in step with `state`, so that an iteration costs what the free
  // set and the support touch, not the whole mesh (a bone's support is a few percent of a
  // character's points, and a solve takes dozens of iterations).
  std::vector<char> state(n, kFree);
  std::vector<int> freeList, fixedNonZero, upper;  // free; held at a non-zero value; pinned at 1
  for (int i = 0; i < n; ++i) {
    if (held_[i]) {
      state[i] = kHeld;
      x[i] = values[i];
      if (x[i] != 0.0) fixedNonZero.push_back(i);
    } else if (!(guess[i] > freeAbove)) {
      state[i] = kLower;  // NaN lands here too
    } else if (guess[i] >= 1.0) {
      state[i] = kUpper;
      x[i] = 1.0;
      upper.push_back(i);
    } else {
      freeList.push_back(i);
    }
  }
  // Free variables are eliminated in the shared factorisation's order (see the constructor).
  const bool inOrder = !elimination_.empty();
  auto byOrder = [&](int a, int b) { return inOrder ? rank_[a] < rank_[b] : a < b; };
  std::sort(freeList.begin(), freeList.end(), byOrder);

  std::vector<int> slot(n, -1), touched, support, released;
  std::vector<char> mark(n, 0);
  Eigen::VectorXd qx = Eigen::VectorXd::Zero(n);
  // qx = Q x over the columns in `cols`; `touched` lists the rows it wrote (the rest stay 0).
  auto gradient = [&](const std::vector<int>& cols) {
    for (int j : cols) {
      const double xj = x[j];
      if (xj == 0.0) continue;
      for (SpMat::InnerIterator it(q_, j); it; ++it) {
        const int r = static_cast<int>(it.row());
        if (!mark[r]) {
          mark[r] = 1;
          touched.push_back(r);
        }
        qx[r] += it.value() * xj;
      }
    }
  };
  auto clearGradient = [&] {
    for (int r : touched) {
      qx[r] = 0.0;
      mark[r] = 0;
    }
    touched.clear();
  };
  std::vector<std::pair<int, double>> column;
  std::vector<int> outer, inner;
  std::vector<double> value;
  // The last factorisation, of Q on the free set `base` (in elimination order), and what
  // solving through it needs: a free set that differs from `base` by `added` (free now, not
  // in base) and `dropped` (in base, pinned now) is solved as Q_bb plus a bordered correction,
  // its Schur complement, with one back substitution per changed variable (kept in wCache for
  // the next iterations) instead of a factorisation. Writing c_j for Q_bj (j added) or -e_j
  // (j dropped, held at its bound by a multiplier), z = (x_added, multipliers) solves
  //   (G - C^T Q_bb^-1 C) z = h - C^T Q_bb^-1 r_b,  G = [Q_aa 0; 0 0], h = (r_a, -x_dropped),
  // and then x_b = Q_bb^-1 (r_b - C z).
  Eigen::SimplicialLDLT<SpMat, Eigen::Lower, Eigen::NaturalOrdering<int>> baseLdlt;
  std::vector<int> base, baseSlot(n, -1), added, dropped;
  std::unordered_map<int, Eigen::VectorXd> wCache;
  bool haveBase = false, exactNext = false;
  auto solveByUpdate = [&]() -> bool {
    const int nb = static_cast<int>(base.size()), na = static_cast<int>(added.size());
    const int k = na + static_cast<int>(dropped.size());
    support = fixedNonZero;
    for (int j : upper)
      if (baseSlot[j] < 0) support.push_back(j);  // the dropped at 1 are unknowns held by multipliers
    gradient(support);
    Eigen::VectorXd rb(nb), ra(na);
    for (int i = 0; i < nb; ++i) rb[i] = -qx[base[i]];
    for (int a = 0; a < na; ++a) ra[a] = -qx[added[a]];
    clearGradient();
    auto var = [&](int p) { return p < na ? added[p] : dropped[p - na]; };
    // c_p^T v for a vector v over base.
    auto cDot = [&](int p, const Eigen::VectorXd& v) {
      const int j = var(p);
      if (p >= na) return -v[baseSlot[j]];
      double sum = 0;
      for (SpMat::InnerIterator it(q_, j); it; ++it)
        if (const int r = baseSlot[it.row()]; r >= 0) sum += it.value() * v[r];
      return sum;
    };
    std::vector<const Eigen::VectorXd*> w(k);
    for (int p = 0; p < k; ++p) {
      const int j = var(p);
      auto found = wCache.find(j);
      if (found == wCache.end()) {
        Eigen::VectorXd c = Eigen::VectorXd::Zero(nb);
        if (p >= na) {
          c[baseSlot[j]] = -1.0;
        } else {
          for (SpMat::InnerIterator it(q_, j); it; ++it)
            if (const int r = baseSlot[it.row()]; r >= 0) c[r] = it.value();
        }
        found = wCache.emplace(j, baseLdlt.solve(c)).first;
      }
      w[p] = &found->second;
    }
    const Eigen::VectorXd t = baseLdlt.solve(rb);
    Eigen::MatrixXd schur(k, k);
    Eigen::VectorXd h(k);
    for (int p = 0; p < k; ++p) {
      for (int q = 0; q < k; ++q)
        schur(p, q) = (p < na && q < na ? q_.coeff(added[p], added[q]) : 0.0) - cDot(p, *w[q]);
      h[p] = (p < na ? ra[p] : -x[var(p)]) - cDot(p, t);
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(schur);
    if (!lu.isInvertible()) return false;
    const Eigen::VectorXd z = lu.solve(h);
    if (!z.allFinite()) return false;
    Eigen::VectorXd xb = t;
    for (int q = 0; q < k; ++q) xb -= z[q] * *w[q];
    for (int i = 0; i < nb; ++i)
      if (state[base[i]] == kFree) x[base[i]] = xb[i];
    for (int a = 0; a < na; ++a) x[added[a]] = z[a];
    return true;
  };
  for (; s.iterations < maxIterations; ++s.iterations) {
    if (keepGoing && !keepGoing()) {
      s.cancelled = true;
      break;
    }
    // Solve Q_ff x_f = -Q_fp x_p on the free set f (p: held and pinned; the pinned at 0 add nothing).
    for (size_t k = 0; k < freeList.size(); ++k) slot[freeList[k]] = static_cast<int>(k);
    bool updated = false;  // solved through the last factorisation and a small correction
    if (!freeList.empty() && haveBase && !exactNext) {
      added.clear();
      dropped.clear();
      for (int j : freeList)
        if (baseSlot[j] < 0) added.push_back(j);
      for (int j : base)
        if (state[j] != kFree) dropped.push_back(j);
      if (static_cast<int>(added.size() + dropped.size()) <= kMaxUpdate) updated = solveByUpdate();
      s.updates += updated;
    }
    exactNext = false;
    if (!freeList.empty() && !updated) {
      const int m = static_cast<int>(freeList.size());
      support = fixedNonZero;
      support.insert(support.end(), upper.begin(), upper.end());
      gradient(support);
      Eigen::VectorXd rhs(m);
      for (int k = 0; k < m; ++k) rhs[k] = -qx[freeList[k]];
      clearGradient();
      // Q_ff's lower triangle, column by column (all the factorisation reads).
      outer.assign(m + 1, 0);
      inner.clear();
      value.clear();
      for (int k = 0; k < m; ++k) {
        column.clear();
        for (SpMat::InnerIterator it(q_, freeList[k]); it; ++it)
          if (const int r = slot[it.row()]; r >= k) column.emplace_back(r, it.value());
        std::sort(column.begin(), column.end());
        for (const auto& [r, v] : column) {
          inner.push_back(r);
          value.push_back(v);
        }
        outer[k + 1] = static_cast<int>(inner.size());
      }
      SpMat lower(m, m);
      lower.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
      std::copy(outer.begin(), outer.end(), lower.outerIndexPtr());
      std::copy(inner.begin(), inner.end(), lower.innerIndexPtr());
      std::copy(value.begin(), value.end(), lower.valuePtr());
      Eigen::VectorXd xf;
      if (inOrder) {
        // Kept: the next iterations' free sets differ from this one by a few variables.
        for (int j : base) baseSlot[j] = -1;
        haveBase = false;
        wCache.clear();
        baseLdlt.compute(lower);
        if (baseLdlt.info() != Eigen::Success) {
          s.failed = true;
          break;
        }
        xf = baseLdlt.solve(rhs);
        base = freeList;
        for (int k = 0; k < m; ++k) baseSlot[base[k]] = k;
        haveBase = true;
      } else if (!solveSparse(lower, rhs, false, xf)) {
        s.failed = true;
        break;
      }
      for (int k = 0; k < m; ++k) x[freeList[k]] = xf[k];
    }
    // Pin what left [0, 1] at the bound it crossed, and release pinned variables whose
    // multiplier points inward (moving into the box lowers the energy), judged at this solve's
    // x; the gradient Q x is needed only there, and it is non-zero only next to x's support.
    // At first both sets change at once (a primal-dual active-set step: few iterations, but it
    // can cycle on some meshes, measured on two of BrainStem's parts); after kCarefulAfter
    // iterations releases wait until nothing is left to pin and then free only the worst
    // variable, the cautious primal rule.
    const bool careful = s.iterations >= kCarefulAfter;
    bool changed = false;
    auto pin = [&] {
      for (int j : freeList)
        if (x[j] < 0.0 || x[j] > 1.0 || std::isnan(x[j])) {
          state[j] = x[j] > 1.0 ? kUpper : kLower;
          if (state[j] == kUpper) upper.push_back(j);
          changed = true;
        }
    };
    released.clear();
    if (careful) pin();
    if (!careful || !changed) {
      support = fixedNonZero;
      support.insert(support.end(), upper.begin(), upper.end());
      support.insert(support.end(), freeList.begin(), freeList.end());
      gradient(support);
      int worst = -1;
      double worstBy = 0;
      for (int i : touched) {
        const double by = state[i] == kLower ? -qx[i] / diag_[i] : state[i] == kUpper ? qx[i] / diag_[i] : 0.0;
        if (by <= tolerance) continue;
        if (!careful) {
          released.push_back(i);
        } else if (by > worstBy || (by == worstBy && i < worst)) {
          worstBy = by;
          worst = i;
        }
      }
      clearGradient();
      if (worst >= 0) released.push_back(worst);
      for (int i : released) state[i] = kFree;
      changed = changed || !released.empty();
    }
    if (!careful) pin();
    for (int j : freeList)
      if (state[j] == kLower) x[j] = 0.0;
      else if (state[j] == kUpper) x[j] = 1.0;
    for (int j : freeList) slot[j] = -1;
    if (!changed && updated) {
      exactNext = true;  // the answer comes from a factorisation of its own free set
      continue;
    }
    if (!changed) {
      s.converged = true;
      ++s.iterations;
      break;
    }
    // The next free set: the free that stayed free, and the released, in elimination order.
    freeList.erase(std::remove_if(freeList.begin(), freeList.end(), [&](int j) { return state[j] != kFree; }),
                   freeList.end());
    freeList.insert(freeList.end(), released.begin(), released.end());
    std::sort(freeList.begin(), freeList.end(), byOrder);
    upper.erase(std::remove_if(upper.begin(), upper.end(), [&](int j) { return state[j] != kUpper; }), upper.end());
  }
  return s;
}

}  // namespace skin::weights
