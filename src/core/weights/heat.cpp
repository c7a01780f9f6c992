#include "core/weights/heat.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/mesh/bounds.h"
#include "core/mesh/components.h"
#include "core/mesh/laplacian.h"
#include "core/mesh/surface.h"
#include "core/mesh/triangle_bvh.h"

namespace skin::weights {

HeatResult heatWeights(const Primitive& prim, const std::vector<Bone>& bones, int maxInfluences, const Progress& progress) {
  HeatResult r;
  const size_t nv = prim.vertexCount();
  r.weights.resize(nv);
  if (bones.empty() || nv == 0) {
    r.notes.push_back("no bones or no vertices: nothing to weight");
    return r;
  }
  auto report = [&](float share) { return !progress || progress(share); };

  // The welded surface.
  const WeldedSurface surface = weldSurface(prim);
  const Topology& topo = surface.topology;
  const std::vector<glm::vec3>& pts = surface.points;
  const std::vector<glm::uvec3>& tris = surface.triangles;
  const float size = surface.size;
  const size_t n = topo.points();
  if (surface.degenerate) r.notes.push_back(std::to_string(surface.degenerate) + " degenerate triangles left out of the solve");

  // Each point's nearest visible bone (the bones in order of distance, a few tried).
  const TriangleBvh bvh(pts, tris);
  std::vector<int> seen(n, -1), nearest(n, 0);
  std::vector<float> seenDistance(n, 0);
  for (size_t p = 0; p < n; ++p) {
    std::vector<std::pair<float, int>> order;
    for (size_t b = 0; b < bones.size(); ++b) order.emplace_back(distanceToBone(bones[b], pts[p]), static_cast<int>(b));
    std::sort(order.begin(), order.end());
    nearest[p] = order[0].second;
    for (size_t k = 0; k < order.size() && k < 6; ++k) {
      const Bone& b = bones[order[k].second];
      if (!bvh.crosses(pts, pts[p], closestOnBone(b, pts[p]), static_cast<uint32_t>(p))) {
        seen[p] = order[k].second;
        seenDistance[p] = order[k].first;
        break;
      }
    }
    if (seen[p] < 0) ++r.hiddenPoints;
    if (p % 4096 == 0 && !report(0.3f * static_cast<float>(p) / static_cast<float>(n))) {
      r.cancelled = true;
      r.notes.push_back("cancelled");
      return r;
    }
  }

  // Islands: where no point sees a bone, the nearest bone stands in (and the notes say so).
  const Components islands = connectedComponents(topo.neighbours);
  r.islands = islands.count();
  for (size_t id = 0; id < islands.count(); ++id) {
    const auto& members = islands.members[id];
    if (std::any_of(members.begin(), members.end(), [&](uint32_t q) { return seen[q] >= 0; })) continue;
    ++r.fallbackIslands;
    for (uint32_t q : members) {
      seen[q] = nearest[q];
      seenDistance[q] = distanceToBone(bones[nearest[q]], pts[q]);
    }
    r.notes.push_back("island " + std::to_string(id) + " (" + std::to_string(members.size()) +
                      " points) sees no bone: weighted by the nearest bone instead");
  }

  // (L + M H) w_i = M H p_i, L the cotangent Laplacian, M the barycentric areas.
  const CotangentLaplacian lap = cotangentLaplacian(pts, tris);
  std::vector<double> mass(lap.mass.data(), lap.mass.data() + n);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<size_t>(lap.L.nonZeros()) + n);
  for (Eigen::Index k = 0; k < lap.L.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(lap.L, k); it; ++it) entries.emplace_back(it.row(), it.col(), it.value());
  const double minMass = 1e-12 * static_cast<double>(size) * size;
  for (size_t p = 0; p < n; ++p) {
    const double d = std::max<double>(seenDistance[p], 1e-4 * size);
    const double h = seen[p] >= 0 ? 1.0 / (d * d) : 0.0;
    // Points on no triangle (a loose vertex) get a tiny mass so that H still pins them.
    mass[p] = std::max(mass[p], minMass);
    entries.emplace_back(p, p, mass[p] * h);
  }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  solver.compute(A);
  if (!report(0.45f)) {
    r.cancelled = true;
    r.notes.push_back("cancelled");
    return r;
  }
  std::vector<std::vector<std::pair<uint16_t, float>>> perPoint(n);
  const bool factored = solver.info() == Eigen::Success;
  if (!factored) r.notes.push_back("the heat system could not be factored; every point takes its nearest visible bone");
  for (size_t b = 0; b < bones.size() && factored; ++b) {
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n));
    bool any = false;
    for (size_t p = 0; p < n; ++p)
      if (seen[p] == static_cast<int>(b)) {
        const double d = std::max<double>(seenDistance[p], 1e-4 * size);
        rhs[static_cast<Eigen::Index>(p)] = mass[p] / (d * d);
        any = true;
      }
    if (any) {
      const Eigen::VectorXd w = solver.solve(rhs);
      for (size_t p = 0; p < n; ++p) {
        const double x = w[static_cast<Eigen::Index>(p)];
        if (x > 1e-4 && std::isfinite(x)) perPoint[p].emplace_back(static_cast<uint16_t>(bones[b].joint), static_cast<float>(std::min(x, 1.0)));
      }
    }
    if (!report(0.45f + 0.55f * static_cast<float>(b + 1) / static_cast<float>(bones.size()))) {
      r.cancelled = true;
      r.notes.push_back("cancelled");
      return r;
    }
  }
  for (size_t p = 0; p < n; ++p) {
    paint::Influences list;
    for (const auto& [j, w] : perPoint[p]) list.push_back({j, w});
    if (list.empty()) {
      list.push_back({static_cast<uint16_t>(bones[seen[p] >= 0 ? seen[p] : nearest[p]].joint), 1.0f});
      ++r.fallbackVertices;
    }
    keepLargest(list, maxInfluences);
    for (uint32_t v : topo.members[p]) r.weights[v] = list;
  }
  if (r.hiddenPoints)
    r.notes.push_back(std::to_string(r.hiddenPoints) + " points see no bone; their weights diffuse from their neighbours");
  return r;
}

}  // namespace skin::weights
