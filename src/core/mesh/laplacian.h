#pragma once
// The cotangent Laplacian of a triangle mesh and its lumped mass matrix (Pinkall and Polthier
// 1993), the operators bone heat and BBW are built from, as libigl builds bbw from cotmatrix and
// massmatrix; written once so that every method discretises the surface the same way. Sign: L is
// the positive semi-definite stiffness matrix (the weak form of -Delta; libigl's cotmatrix is its
// negative), which is the form heat's L + M H and BBW's L M^-1 L are assembled from.
#include <vector>

#include <Eigen/Sparse>
#include <glm/glm.hpp>

namespace skin {

struct CotangentLaplacian {
  // #points by #points, symmetric, rows summing to 0: for each edge ij, L_ij = -(cot a + cot b) / 2
  // with a and b the angles opposite it, and L_ii = -sum_j L_ij. Each cotangent is clamped to
  // [-1000, 1000] so that a sliver triangle cannot dominate its neighbourhood.
  Eigen::SparseMatrix<double> L;
  // The diagonal of the lumped (barycentric) mass matrix M: a third of the area of each triangle
  // to each of its corners. 0 for a point on no triangle; the caller decides what stands in.
  Eigen::VectorXd mass;
  Eigen::SparseMatrix<double> massMatrix() const;
};

// `triangles` index `points` and should hold no degenerate triangle (core/mesh/surface.h).
CotangentLaplacian cotangentLaplacian(const std::vector<glm::vec3>& points, const std::vector<glm::uvec3>& triangles);

}  // namespace skin
