// SparseCholesky::solve_lower_units, the sparse columns L^-1 P e_d visited
// along the elimination tree, several at once: against the dense inverse of
// the same matrix (a 3-D 7-point Laplacian with a shifted diagonal, whose
// nested dissection gives supernodes from one column to dense separators),
// K^-1_ab = w_a . w_b, and against the whole forward solve solve_lower(e_d),
// entry by entry.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "guideway/solvers/sparse_cholesky.hpp"

namespace guideway {
namespace {

Eigen::SparseMatrix<double> shifted_laplacian(int n) {
  const auto index = [n](int i, int j, int k) { return (k * n + j) * n + i; };
  std::vector<Eigen::Triplet<double>> entries;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int row = index(i, j, k);
        entries.emplace_back(row, row, 6.5);
        const int neighbours[3][3] = {{i + 1, j, k}, {i, j + 1, k}, {i, j, k + 1}};
        for (const auto& p : neighbours) {
          if (p[0] >= n || p[1] >= n || p[2] >= n) continue;
          entries.emplace_back(row, index(p[0], p[1], p[2]), -1.0);
          entries.emplace_back(index(p[0], p[1], p[2]), row, -1.0);
        }
      }
  Eigen::SparseMatrix<double> A(n * n * n, n * n * n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

TEST(SparseLowerUnit, ColumnsGiveTheInverseAndMatchTheWholeForwardSolve) {
  const Eigen::SparseMatrix<double> A = shifted_laplacian(9);  // 729 DOF
  SparseCholesky factor;
  ASSERT_FALSE(factor.factorize(A).has_value());
  const Eigen::MatrixXd inverse = Eigen::MatrixXd(A).inverse();
  // DOF on paths that share supernodes, and ones in disjoint subtrees.
  const std::vector<int> dofs{0, 1, 40, 364, 365, 500, 728};
  const std::vector<SparseCholesky::LowerColumn> columns = factor.solve_lower_units(dofs);
  ASSERT_EQ(columns.size(), dofs.size());
  std::size_t stored = 0;
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    const int d = dofs[i];
    const SparseCholesky::LowerColumn& w = columns[i];
    stored += w.index.size();
    EXPECT_TRUE(std::is_sorted(w.index.begin(), w.index.end()));
    // Every entry of the whole forward solve outside the path is zero.
    const Eigen::VectorXd full = factor.solve_lower(Eigen::VectorXd::Unit(A.rows(), d));
    Eigen::VectorXd sparse = Eigen::VectorXd::Zero(A.rows());
    w.scatter(1.0, sparse);
    EXPECT_LE((full - sparse).cwiseAbs().maxCoeff(), 1e-15 * full.cwiseAbs().maxCoeff()) << d;
    EXPECT_NEAR(w.dot(full), full.squaredNorm(), 1e-14 * full.squaredNorm());
    // Solved alone, the column has the same path and the same entries.
    const SparseCholesky::LowerColumn alone = factor.solve_lower_units({d}).front();
    EXPECT_EQ(alone.index, w.index) << d;
    for (std::size_t k = 0; k < w.value.size(); ++k)
      EXPECT_NEAR(alone.value[k], w.value[k], 1e-15 * full.cwiseAbs().maxCoeff()) << d;
  }
  // The path is a small part of the column: the point of the method.
  EXPECT_LT(stored, dofs.size() * A.rows() / 2);
  for (std::size_t a = 0; a < dofs.size(); ++a)
    for (std::size_t b = 0; b < dofs.size(); ++b) {
      const double exact = inverse(dofs[a], dofs[b]);
      EXPECT_NEAR(columns[a].dot(columns[b]), exact, 1e-13 * inverse.cwiseAbs().maxCoeff())
          << dofs[a] << ", " << dofs[b];
    }
}

// The product of two columns runs over their paths' common tail only (the
// elimination tree is postordered): every pair of 64 DOF spread over the
// nested dissection's subtrees, its separators and the root.
TEST(SparseLowerUnit, PathProductsOfManyPairsGiveTheInverse) {
  const Eigen::SparseMatrix<double> A = shifted_laplacian(8);  // 512 DOF
  SparseCholesky factor;
  ASSERT_FALSE(factor.factorize(A).has_value());
  const Eigen::MatrixXd inverse = Eigen::MatrixXd(A).inverse();
  std::vector<int> dofs;
  for (int d = 0; d < A.rows(); d += 8) dofs.push_back(d);
  const std::vector<SparseCholesky::LowerColumn> columns = factor.solve_lower_units(dofs);
  const double scale = inverse.cwiseAbs().maxCoeff();
  for (std::size_t a = 0; a < columns.size(); ++a)
    for (std::size_t b = 0; b < columns.size(); ++b)
      ASSERT_NEAR(columns[a].dot(columns[b]), inverse(8 * a, 8 * b), 1e-13 * scale)
          << a << ", " << b;
}

}  // namespace
}  // namespace guideway
