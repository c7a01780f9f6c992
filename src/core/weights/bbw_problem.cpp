#include "core/weights/bbw_problem.h"

#include <algorithm>
#include <cmath>

#include "core/mesh/components.h"
#include "core/mesh/laplacian.h"

namespace skin::weights {

using SpMat = Eigen::SparseMatrix<double>;

std::vector<char> BbwProblem::held() const {
  std::vector<char> h(handleOf.size(), 0);
  for (size_t p = 0; p < h.size(); ++p) h[p] = handleOf[p] >= 0 || fallback[p];
  return h;
}

Eigen::VectorXd BbwProblem::heldValues(size_t bone) const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(handleOf.size()));
  for (size_t p = 0; p < handleOf.size(); ++p)
    if (handleOf[p] == static_cast<int>(bone)) v[static_cast<Eigen::Index>(p)] = 1.0;
  return v;
}

BbwProblem bbwProblem(const Primitive& prim, const std::vector<Bone>& bones) {
  BbwProblem r;
  r.surface = weldSurface(prim);
  const Topology& topo = r.surface.topology;
  const std::vector<glm::vec3>& pts = r.surface.points;
  const float size = r.surface.size;
  const int n = static_cast<int>(topo.points());
  r.handleOf.assign(n, -1);
  r.fallback.assign(n, 0);
  if (n == 0) return r;
  if (r.surface.degenerate)
    r.notes.push_back(std::to_string(r.surface.degenerate) + " degenerate triangles left out of the energy");

  // Cotangent Laplacian L and lumped mass M; Q = L M^-1 L (the bilaplacian energy).
  const CotangentLaplacian lap = cotangentLaplacian(pts, r.surface.triangles);
  const SpMat& L = lap.L;
  const Eigen::VectorXd& mass = lap.mass;
  double meanMass = 0;
  for (int p = 0; p < n; ++p) meanMass += mass[p];  // in point order, not Eigen's vectorised (reordered) sum
  meanMass = std::max(meanMass / n, 1e-30);
  Eigen::VectorXd invMass(n);
  for (int p = 0; p < n; ++p) invMass[p] = 1.0 / std::max(mass[p], 1e-6 * meanMass);
  r.Q = L * invMass.asDiagonal() * L;
  // A whisper of regularisation keeps points on no triangle (and flat directions) determined.
  for (int p = 0; p < n; ++p) r.Q.coeffRef(p, p) += 1e-9 * (r.Q.coeff(p, p) + 1.0 / (meanMass * 1e3));

  // Handles per bone.
  std::vector<int>& handleOf = r.handleOf;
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
  for (size_t id = 0; id < islands.count(); ++id) {
    const auto& members = islands.members[id];
    if (std::any_of(members.begin(), members.end(), [&](uint32_t q) { return handleOf[q] >= 0; })) continue;
    ++r.fallbackIslands;
    for (uint32_t q : members) r.fallback[q] = 1;
    r.notes.push_back("island " + std::to_string(id) + " (" + std::to_string(members.size()) +
                      " points) has no bone handle: weighted by the nearest bone instead");
  }
  return r;
}

Eigen::VectorXd bbwBoneStart(const BbwProblem& problem, const BoxQp& qp, size_t bone) {
  return qp.unconstrained(problem.heldValues(bone));
}

BoxQpSolution bbwBoneSolution(const BbwProblem& problem, const BoxQp& qp, size_t bone, const Eigen::VectorXd& start,
                              const std::function<bool()>& keepGoing) {
  return qp.solve(problem.heldValues(bone), start, kBbwFreeAbove, keepGoing);
}

BoxQpSolution bbwBoneSolution(const BbwProblem& problem, const BoxQp& qp, size_t bone,
                              const std::function<bool()>& keepGoing) {
  return bbwBoneSolution(problem, qp, bone, bbwBoneStart(problem, qp, bone), keepGoing);
}

}  // namespace skin::weights
