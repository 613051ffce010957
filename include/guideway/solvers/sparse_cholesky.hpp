// Sparse Cholesky factorization K = P^T L L^T P by CHOLMOD (supernodal, with
// BLAS), factor once and solve many times; the solves run on the supernodal
// factor with Eigen's dense kernels, free of BLAS's process-wide lock, so
// several threads can solve at once. A matrix that is not positive definite -
// a mechanism - is reported with the DOF at which the pivot failed.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace guideway {

class SparseCholesky {
 public:
  SparseCholesky();
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;
  SparseCholesky(SparseCholesky&&) noexcept;
  SparseCholesky& operator=(SparseCholesky&&) noexcept;

  // Symbolic analysis (fill-reducing ordering) of the pattern of A.
  void analyze(const Eigen::SparseMatrix<double>& A);
  // Numeric factorization of A (same pattern as analyzed; analyzes if needed).
  // Returns the index of a DOF at which A is singular or indefinite: a zero or
  // negative pivot, or a pivot below `singular_tolerance` times that DOF's
  // diagonal entry. std::nullopt on success.
  std::optional<int> factorize(const Eigen::SparseMatrix<double>& A,
                               double singular_tolerance = 1e-11);

  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B) const;
  // y = L^-1 P b and x = P^T L^-T y: the half solves for symmetric
  // transformations such as L^-1 M L^-T.
  Eigen::VectorXd solve_lower(const Eigen::VectorXd& b) const;
  Eigen::VectorXd solve_lower_transposed(const Eigen::VectorXd& y) const;

  // L^-1 P e_dof, which is sparse: its nonzeros lie in the supernodes on the
  // elimination tree's path from the DOF's supernode to the root (Gilbert &
  // Peierls 1988; Davis, Direct Methods for Sparse Linear Systems, §3.2), and
  // only those are visited - a small part of a whole forward solve. Since
  // K^-1 = P^T L^-T L^-1 P, (K^-1)_ab = lower_unit(a) . lower_unit(b).
  struct LowerColumn {
    std::vector<int> index;  // in the factor's order, ascending
    std::vector<double> value;
    // The entries as runs of consecutive indices (a supernode's columns, or
    // several supernodes' next to each other): value[position...] holds
    // index first, first + 1, ..., first + length - 1.
    struct Run {
      int position, first, length;
    };
    std::vector<Run> runs;
    double dot(const LowerColumn& other) const;
    double dot(const Eigen::VectorXd& y) const;             // y in the factor's order
    void scatter(double factor, Eigen::VectorXd& y) const;  // y += factor * this
  };
  // The columns of several DOF at once: the supernodes on the union of their
  // paths are read once for all of them, as a block of right-hand sides
  // (DOF near each other share most of their paths).
  std::vector<LowerColumn> solve_lower_units(const std::vector<int>& dofs) const;

  int rows() const { return rows_; }
  bool factorized() const { return factorized_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int rows_ = 0;
  bool factorized_ = false;
};

}  // namespace guideway
