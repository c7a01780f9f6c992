#include "core/weights/bbw.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

#include "core/mesh/components.h"
#include "core/mesh/laplacian.h"
#include "core/mesh/surface.h"

namespace skin::weights {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// The submatrix of `q` on the free indices (`slot[i]` >= 0 numbers them).
SpMat restrict(const SpMat& q, const std::vector<int>& slot, int freeCount) {
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < q.outerSize(); ++k)
    for (SpMat::InnerIterator it(q, k); it; ++it)
      if (slot[it.row()] >= 0 && slot[it.col()] >= 0) t.emplace_back(slot[it.row()], slot[it.col()], it.value());
  SpMat out(freeCount, freeCount);
  out.setFromTriplets(t.begin(), t.end());
  return out;
}

}  // namespace

BbwResult bbwWeights(const Primitive& prim, const std::vector<Bone>& bones, int maxInfluences, const Progress& progress) {
  BbwResult r;
  const size_t nv = prim.vertexCount();
  r.weights.resize(nv);
  if (bones.empty() || nv == 0) return r;
  auto report = [&](float share) { return !progress || progress(share); };
  const WeldedSurface surface = weldSurface(prim);
  const Topology& topo = surface.topology;
  const std::vector<glm::vec3>& pts = surface.points;
  const float size = surface.size;
  const int n = static_cast<int>(topo.points());
  if (surface.degenerate) r.notes.push_back(std::to_string(surface.degenerate) + " degenerate triangles left out of the energy");

  // Cotangent Laplacian L and lumped mass M; Q = L M^-1 L (the bilaplacian energy).
  const CotangentLaplacian lap = cotangentLaplacian(pts, surface.triangles);
  const SpMat& L = lap.L;
  const Eigen::VectorXd& mass = lap.mass;
  double meanMass = 0;
  for (int p = 0; p < n; ++p) meanMass += mass[p];  // in point order, not Eigen's vectorised (reordered) sum
  meanMass = std::max(meanMass / n, 1e-30);
  Eigen::VectorXd invMass(n);
  for (int p = 0; p < n; ++p) invMass[p] = 1.0 / std::max(mass[p], 1e-6 * meanMass);
  SpMat Q = L * invMass.asDiagonal() * L;
  // A whisper of regularisation keeps points on no triangle (and flat directions) determined.
  for (int p = 0; p < n; ++p) Q.coeffRef(p, p) += 1e-9 * (Q.coeff(p, p) + 1.0 / (meanMass * 1e3));

  // Handles per bone.
  std::vector<int> handleOf(n, -1);
  for (size_t b = 0; b < bones.size(); ++b) {
    std::vector<std::pair<float, int>> middle;
    int nearest = 0;
    float nearestD = 1e30f;
    for (int p = 0; p < n; ++p) {
      const glm::vec3 d = bones[b].tail - bones[b].head;
      const float len2 = glm::dot(d, d);
      const float t = len2 > 0 ? glm::dot(pts[p] - bones[b].head, d) / len2 : 0.5f;
      const float dist = distanceToBone(bones[b], pts[p]);
      if (dist < nearestD) {
        nearestD = dist;
        nearest = p;
      }
      if (t >= 0.15f && t <= 0.85f) middle.emplace_back(dist, p);
    }
    std::sort(middle.begin(), middle.end());
    bool any = false;
    for (const auto& [dist, p] : middle) {
      if (dist > 1.15f * middle.front().first + 1e-6f * size) break;
      // The nearest bone must be this one: a handle never sits on another bone's flesh.
      bool mine = true;
      for (size_t o = 0; o < bones.size() && mine; ++o)
        if (o != b && distanceToBone(bones[o], pts[p]) < dist) mine = false;
      if (mine && handleOf[p] < 0) {
        handleOf[p] = static_cast<int>(b);
        any = true;
      }
    }
    if (!any && handleOf[nearest] < 0) handleOf[nearest] = static_cast<int>(b);
  }
  // Islands without any handle cannot be solved: their points take the nearest bone, reported.
  const Components islands = connectedComponents(topo.neighbours);
  r.islands = islands.count();
  std::vector<char> fallback(n, 0);
  for (size_t id = 0; id < islands.count(); ++id) {
    const auto& members = islands.members[id];
    if (std::any_of(members.begin(), members.end(), [&](uint32_t q) { return handleOf[q] >= 0; })) continue;
    ++r.fallbackIslands;
    for (uint32_t q : members) fallback[q] = 1;
    r.notes.push_back("island " + std::to_string(id) + " (" + std::to_string(members.size()) +
                      " points) has no bone handle: weighted by the nearest bone instead");
  }

  std::vector<std::vector<std::pair<uint16_t, double>>> perPoint(n);
  for (size_t b = 0; b < bones.size(); ++b) {
    // x: fixed at handles (1 on this bone's, 0 on the others') and on fallback islands (0);
    // the rest free, starting with no bound active.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> state(n, 0);  // 0 free, 1 fixed by a handle, 2 at lower bound, 3 at upper bound
    for (int p = 0; p < n; ++p) {
      if (handleOf[p] >= 0) {
        state[p] = 1;
        x[p] = handleOf[p] == static_cast<int>(b) ? 1.0 : 0.0;
      } else if (fallback[p]) {
        state[p] = 1;
      }
    }
    int iterations = 0;
    for (; iterations < 60; ++iterations) {
      std::vector<int> slot(n, -1);
      int freeCount = 0;
      for (int p = 0; p < n; ++p)
        if (state[p] == 0) slot[p] = freeCount++;
      if (freeCount > 0) {
        // Q_ff x_f = -Q_fc x_c: the free part of x must not count in Q x, so it is zeroed first.
        Eigen::VectorXd rhs(freeCount);
        Eigen::VectorXd xc = x;
        for (int p = 0; p < n; ++p)
          if (slot[p] >= 0) xc[p] = 0.0;
        const Eigen::VectorXd qxc = Q * xc;
        for (int p = 0; p < n; ++p)
          if (slot[p] >= 0) rhs[slot[p]] = -qxc[p];
        Eigen::SimplicialLDLT<SpMat> solver(restrict(Q, slot, freeCount));
        if (solver.info() != Eigen::Success) {
          r.notes.push_back("bone " + std::to_string(b) + ": the energy could not be factored");
          break;
        }
        const Eigen::VectorXd xf = solver.solve(rhs);
        for (int p = 0; p < n; ++p)
          if (slot[p] >= 0) x[p] = xf[slot[p]];
      }
      // Pin what left [0, 1]; release pinned variables whose multipliers point inward.
      bool changed = false;
      for (int p = 0; p < n; ++p)
        if (state[p] == 0 && (x[p] < 0.0 || x[p] > 1.0)) {
          state[p] = x[p] < 0.0 ? 2 : 3;
          x[p] = x[p] < 0.0 ? 0.0 : 1.0;
          changed = true;
        }
      if (!changed) {
        const Eigen::VectorXd g = Q * x;  // the gradient of 1/2 x^T Q x
        for (int p = 0; p < n; ++p) {
          if ((state[p] == 2 && g[p] < -1e-12) || (state[p] == 3 && g[p] > 1e-12)) {
            state[p] = 0;  // moving inward lowers the energy: free it again
            changed = true;
          }
        }
      }
      if (!changed) break;
      if (!report(static_cast<float>(b) / static_cast<float>(bones.size()))) break;  // cancel between iterations
    }
    if (std::none_of(handleOf.begin(), handleOf.end(), [&](int h) { return h == static_cast<int>(b); }))
      r.notes.push_back("bone " + std::to_string(b) + " has no handle vertex of its own: it gets no weight");
    r.activeSetIterations = std::max(r.activeSetIterations, iterations + 1);
    for (int p = 0; p < n; ++p) {
      r.worstBoundViolation = std::max<float>(r.worstBoundViolation, static_cast<float>(std::max(-x[p], x[p] - 1.0)));
      if (x[p] > 1e-4) perPoint[p].emplace_back(static_cast<uint16_t>(bones[b].joint), x[p]);
    }
    if (!report(static_cast<float>(b + 1) / static_cast<float>(bones.size()))) {
      r.cancelled = true;
      r.notes.push_back("cancelled");
      return r;
    }
  }
  for (int p = 0; p < n; ++p) {
    paint::Influences list;
    for (const auto& [j, w] : perPoint[p]) list.push_back({j, static_cast<float>(w)});
    if (list.empty() || fallback[p]) {
      int nearest = 0;
      float best = 1e30f;
      for (size_t b = 0; b < bones.size(); ++b)
        if (float d = distanceToBone(bones[b], pts[p]); d < best) {
          best = d;
          nearest = static_cast<int>(b);
        }
      list = {{static_cast<uint16_t>(bones[nearest].joint), 1.0f}};
      ++r.fallbackVertices;
    }
    keepLargest(list, maxInfluences);
    for (uint32_t v : topo.members[p]) r.weights[v] = list;
  }
  return r;
}

}  // namespace skin::weights
