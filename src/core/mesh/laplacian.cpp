#include "core/mesh/laplacian.h"

#include <algorithm>

namespace skin {

CotangentLaplacian cotangentLaplacian(const std::vector<glm::vec3>& pts, const std::vector<glm::uvec3>& tris) {
  const Eigen::Index n = static_cast<Eigen::Index>(pts.size());
  CotangentLaplacian out;
  out.mass = Eigen::VectorXd::Zero(n);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(tris.size() * 12);
  for (const auto& t : tris) {
    const uint32_t v[3] = {t.x, t.y, t.z};
    const double area = 0.5 * glm::length(glm::cross(pts[t.y] - pts[t.x], pts[t.z] - pts[t.x]));
    for (int k = 0; k < 3; ++k) {
      out.mass[v[k]] += area / 3.0;
      // The angle at corner k weighs the opposite edge ij.
      const uint32_t i = v[(k + 1) % 3], j = v[(k + 2) % 3];
      const glm::vec3 a = pts[i] - pts[v[k]], b = pts[j] - pts[v[k]];
      const double s = glm::length(glm::cross(a, b));
      const double w = 0.5 * std::clamp(s > 0 ? glm::dot(a, b) / s : 0.0, -1e3, 1e3);
      entries.emplace_back(i, j, -w);
      entries.emplace_back(j, i, -w);
      entries.emplace_back(i, i, w);
      entries.emplace_back(j, j, w);
    }
  }
  out.L.resize(n, n);
  out.L.setFromTriplets(entries.begin(), entries.end());
  return out;
}

Eigen::SparseMatrix<double> CotangentLaplacian::massMatrix() const {
  Eigen::SparseMatrix<double> m(mass.size(), mass.size());
  std::vector<Eigen::Triplet<double>> d;
  d.reserve(static_cast<size_t>(mass.size()));
  for (Eigen::Index p = 0; p < mass.size(); ++p) d.emplace_back(p, p, mass[p]);
  m.setFromTriplets(d.begin(), d.end());
  return m;
}

}  // namespace skin
