#include "guideway/solvers/sparse_cholesky.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

namespace guideway {

struct SparseCholesky::Impl {
  cholmod_common common{};
  cholmod_factor* factor = nullptr;
  // For solve_lower_units, set by a successful factorize: where each DOF
  // sits in the factor's order, each column's supernode, and each
  // supernode's parent in the elimination tree (-1 at a root).
  std::vector<int> position;
  std::vector<int> supernode_of;
  std::vector<int> parent;
  Impl() {
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = nullptr;
    common.quick_return_if_not_posdef = 1;
    common.supernodal = CHOLMOD_SUPERNODAL;
    common.postorder = 1;  // LowerColumn::dot relies on it
    // AMD and CHOLMOD's nested dissection (METIS with constrained minimum
    // degree), the ordering with the sparser factor kept. CHOLMOD's default
    // tries METIS only when AMD's fill is high; on a long guideway nested
    // dissection gives a factor about a fifth sparser than AMD's (seed
    // example: 1.20 against 1.55 million entries) and a balanced elimination
    // tree, whose paths from a DOF to the root - what solve_lower_units
    // visits - hold a third of AMD's entries.
    common.nmethods = 2;
    common.method[0].ordering = CHOLMOD_AMD;
    common.method[1].ordering = CHOLMOD_NESDIS;
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
};

namespace {

// A read-only CHOLMOD view of the lower triangle of a compressed Eigen matrix.
cholmod_sparse view_lower(const Eigen::SparseMatrix<double>& A) {
  if (!A.isCompressed()) throw std::logic_error("SparseCholesky: matrix must be compressed");
  cholmod_sparse view{};
  view.nrow = static_cast<size_t>(A.rows());
  view.ncol = static_cast<size_t>(A.cols());
  view.nzmax = static_cast<size_t>(A.nonZeros());
  view.p = const_cast<int*>(A.outerIndexPtr());
  view.i = const_cast<int*>(A.innerIndexPtr());
  view.x = const_cast<double*>(A.valuePtr());
  view.stype = -1;  // use the lower triangle only
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  return view;
}

// Diagonal of the supernodal LL^T factor, in permuted order.
Eigen::VectorXd factor_diagonal(const cholmod_factor* L) {
  const int n = static_cast<int>(L->n);
  Eigen::VectorXd diagonal(n);
  const double* x = static_cast<const double*>(L->x);
  const int* super = static_cast<const int*>(L->super);
  const int* pi = static_cast<const int*>(L->pi);
  const int* px = static_cast<const int*>(L->px);
  for (size_t s = 0; s < L->nsuper; ++s) {
    const int first = super[s], last = super[s + 1];
    const int rows_in_supernode = pi[s + 1] - pi[s];
    for (int j = first; j < last; ++j)
      diagonal(j) = x[px[s] + (j - first) + (j - first) * rows_in_supernode];
  }
  return diagonal;
}

}  // namespace

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;
SparseCholesky::SparseCholesky(SparseCholesky&&) noexcept = default;
SparseCholesky& SparseCholesky::operator=(SparseCholesky&&) noexcept = default;

void SparseCholesky::analyze(const Eigen::SparseMatrix<double>& A) {
  if (A.rows() != A.cols()) throw std::invalid_argument("SparseCholesky: matrix is not square");
  cholmod_sparse view = view_lower(A);
  if (impl_->factor) cholmod_free_factor(&impl_->factor, &impl_->common);
  impl_->factor = cholmod_analyze(&view, &impl_->common);
  if (!impl_->factor)
    throw std::runtime_error("CHOLMOD: symbolic analysis failed (out of memory?)");
  rows_ = static_cast<int>(A.rows());
  factorized_ = false;
}

std::optional<int> SparseCholesky::factorize(const Eigen::SparseMatrix<double>& A,
                                             double singular_tolerance) {
  if (!impl_->factor || rows_ != A.rows()) analyze(A);
  cholmod_sparse view = view_lower(A);
  factorized_ = false;
  const int ok = cholmod_factorize(&view, impl_->factor, &impl_->common);
  const int* perm = static_cast<const int*>(impl_->factor->Perm);
  auto original_index = [&](int permuted) { return perm ? perm[permuted] : permuted; };
  if (!ok && impl_->common.status != CHOLMOD_NOT_POSDEF)
    throw std::runtime_error("CHOLMOD: numeric factorization failed (out of memory?)");
  if (impl_->common.status == CHOLMOD_NOT_POSDEF)
    return original_index(static_cast<int>(impl_->factor->minor));
  if (!impl_->factor->is_super)
    throw std::logic_error("CHOLMOD: expected a supernodal factor (common.supernodal)");
  // A pivot that is tiny against its own diagonal entry marks a singular
  // direction lost in round-off (e.g. an unrestrained rigid-body motion).
  const Eigen::VectorXd pivots = factor_diagonal(impl_->factor);
  const Eigen::VectorXd diagonal = A.diagonal();
  for (int j = 0; j < rows_; ++j) {
    const int dof = original_index(j);
    const double pivot_squared = pivots(j) * pivots(j);
    if (!(pivot_squared > singular_tolerance * std::abs(diagonal(dof)))) return dof;
  }
  impl_->position.assign(rows_, 0);
  for (int j = 0; j < rows_; ++j) impl_->position[original_index(j)] = j;
  impl_->supernode_of.assign(rows_, -1);
  const int* super = static_cast<const int*>(impl_->factor->super);
  const int supernodes = static_cast<int>(impl_->factor->nsuper);
  for (int s = 0; s < supernodes; ++s)
    for (int j = super[s]; j < super[s + 1]; ++j) impl_->supernode_of[j] = s;
  // A supernode's parent holds its first row below the diagonal.
  const int* pi = static_cast<const int*>(impl_->factor->pi);
  const int* row = static_cast<const int*>(impl_->factor->s);
  impl_->parent.assign(supernodes, -1);
  for (int s = 0; s < supernodes; ++s) {
    const int width = super[s + 1] - super[s];
    const int* below = row + pi[s] + width;
    const int* end = row + pi[s + 1];
    if (below < end) impl_->parent[s] = impl_->supernode_of[*std::min_element(below, end)];
  }
  factorized_ = true;
  return std::nullopt;
}

namespace {

// The triangular solves with CHOLMOD's supernodal factor, done here with
// Eigen's dense kernels on the factor's own storage instead of
// cholmod_solve. Why: cholmod_solve calls BLAS dtrsv/dgemv once per
// supernode, and OpenBLAS (0.3.21, Debian) takes a process-wide lock in every
// such call for its work buffer; with two sweep jobs solving at once the
// threads spent most of their time waiting on it (a 2-job sweep was slower
// than a 1-job one). Supernode s holds columns super[s] .. super[s+1]-1 of L
// as a dense column-major block of pi[s+1]-pi[s] rows (row indices in
// s[pi[s]...], the first ones the columns themselves) at x[px[s]]
// (Davis & Hager, CHOLMOD user guide, the supernodal factor object).
// Right-hand sides are stored by rows: the updates scatter and gather whole
// rows of X, contiguous for several right-hand sides at once.
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class SupernodalFactor {
 public:
  explicit SupernodalFactor(const cholmod_factor* L)
      : super_(static_cast<const int*>(L->super)),
        pi_(static_cast<const int*>(L->pi)),
        px_(static_cast<const int*>(L->px)),
        rows_(static_cast<const int*>(L->s)),
        values_(static_cast<const double*>(L->x)),
        count_(static_cast<int>(L->nsuper)) {}

  // X <- L^-1 X, in the factor's (permuted) order; X a RowMatrix or a vector.
  template <class Rhs>
  void solve_lower(Rhs& X, Rhs& work) const {
    for (int s = 0; s < count_; ++s) {
      const auto [first, width, height] = shape(s);
      const Block L = block(s, height, width);
      auto diagonal_rows = X.middleRows(first, width);
      L.topRows(width).triangularView<Eigen::Lower>().solveInPlace(diagonal_rows);
      const int below = height - width;
      if (below == 0) continue;
      work.topRows(below).noalias() = L.bottomRows(below) * diagonal_rows;
      const int* rows = rows_ + pi_[s] + width;
      if constexpr (Rhs::ColsAtCompileTime == 1)
        for (int i = 0; i < below; ++i) X(rows[i]) -= work(i);
      else
        for (int i = 0; i < below; ++i) X.row(rows[i]) -= work.row(i);
    }
  }

  // X <- L^-T X, in the factor's (permuted) order.
  template <class Rhs>
  void solve_lower_transposed(Rhs& X, Rhs& work) const {
    for (int s = count_ - 1; s >= 0; --s) {
      const auto [first, width, height] = shape(s);
      const Block L = block(s, height, width);
      auto diagonal_rows = X.middleRows(first, width);
      const int below = height - width;
      if (below > 0) {
        const int* rows = rows_ + pi_[s] + width;
        if constexpr (Rhs::ColsAtCompileTime == 1)
          for (int i = 0; i < below; ++i) work(i) = X(rows[i]);
        else
          for (int i = 0; i < below; ++i) work.row(i) = X.row(rows[i]);
        diagonal_rows.noalias() -= L.bottomRows(below).transpose() * work.topRows(below);
      }
      L.topRows(width).transpose().triangularView<Eigen::Upper>().solveInPlace(diagonal_rows);
    }
  }

  // X <- L^-1 X for right-hand sides that are zero outside `supernodes`, a
  // set closed under parents (a union of paths to the root) in ascending
  // order, so children come before their parents in CHOLMOD's order. X holds
  // only those supernodes' rows, compactly: supernode s's columns from row
  // offset[s] on. A supernode's rows below its diagonal lie in its
  // ancestors, hence in the set.
  void solve_lower_on_paths(const std::vector<int>& supernodes, const std::vector<int>& offset,
                            const std::vector<int>& supernode_of, RowMatrix& X) const {
    RowMatrix work;
    for (int s : supernodes) {
      const auto [first, width, height] = shape(s);
      const Block L = block(s, height, width);
      auto diagonal_rows = X.middleRows(offset[s], width);
      L.topRows(width).triangularView<Eigen::Lower>().solveInPlace(diagonal_rows);
      const int below = height - width;
      if (below == 0) continue;
      work.noalias() = L.bottomRows(below) * diagonal_rows;
      const int* rows = rows_ + pi_[s] + width;
      for (int i = 0; i < below; ++i) {
        const int t = supernode_of[rows[i]];
        X.row(offset[t] + rows[i] - super_[t]) -= work.row(i);
      }
    }
  }

  int first_column(int s) const { return super_[s]; }
  int width(int s) const { return super_[s + 1] - super_[s]; }

  // Rows the work array needs: the largest below-diagonal part of a supernode.
  int work_rows() const {
    int rows = 0;
    for (int s = 0; s < count_; ++s) {
      const auto [first, width, height] = shape(s);
      rows = std::max(rows, height - width);
    }
    return rows;
  }

 private:
  using Block = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
  struct Shape {
    int first, width, height;
  };
  Shape shape(int s) const { return {super_[s], super_[s + 1] - super_[s], pi_[s + 1] - pi_[s]}; }
  Block block(int s, int height, int width) const {
    return Block(values_ + px_[s], height, width, Eigen::OuterStride<>(height));
  }

  const int* super_;
  const int* pi_;
  const int* px_;
  const int* rows_;
  const double* values_;
  int count_;
};

// x = P b (factor order from original order) and its inverse, row by row.
template <class Out, class In>
Out permute(const cholmod_factor* L, const In& B) {
  const int* perm = static_cast<const int*>(L->Perm);
  Out X(B.rows(), B.cols());
  for (Eigen::Index k = 0; k < B.rows(); ++k) X.row(k) = B.row(perm ? perm[k] : k);
  return X;
}

template <class Out, class In>
Out unpermute(const cholmod_factor* L, const In& X) {
  const int* perm = static_cast<const int*>(L->Perm);
  Out B(X.rows(), X.cols());
  for (Eigen::Index k = 0; k < X.rows(); ++k) B.row(perm ? perm[k] : k) = X.row(k);
  return B;
}

}  // namespace

Eigen::MatrixXd SparseCholesky::solve(const Eigen::MatrixXd& B) const {
  if (!factorized_) throw std::logic_error("SparseCholesky: solve before a successful factorize");
  if (B.rows() != rows_) throw std::invalid_argument("SparseCholesky: right-hand side size");
  const SupernodalFactor L(impl_->factor);
  auto X = permute<RowMatrix>(impl_->factor, B);
  RowMatrix work(L.work_rows(), B.cols());
  L.solve_lower(X, work);
  L.solve_lower_transposed(X, work);
  return unpermute<Eigen::MatrixXd>(impl_->factor, X);
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
  if (!factorized_) throw std::logic_error("SparseCholesky: solve before a successful factorize");
  if (b.size() != rows_) throw std::invalid_argument("SparseCholesky: right-hand side size");
  const SupernodalFactor L(impl_->factor);
  auto x = permute<Eigen::VectorXd>(impl_->factor, b);
  Eigen::VectorXd work(L.work_rows());
  L.solve_lower(x, work);
  L.solve_lower_transposed(x, work);
  return unpermute<Eigen::VectorXd>(impl_->factor, x);
}

Eigen::VectorXd SparseCholesky::solve_lower(const Eigen::VectorXd& b) const {
  if (!factorized_) throw std::logic_error("SparseCholesky: solve before a successful factorize");
  const SupernodalFactor L(impl_->factor);
  auto x = permute<Eigen::VectorXd>(impl_->factor, b);
  Eigen::VectorXd work(L.work_rows());
  L.solve_lower(x, work);
  return x;
}

Eigen::VectorXd SparseCholesky::solve_lower_transposed(const Eigen::VectorXd& y) const {
  if (!factorized_) throw std::logic_error("SparseCholesky: solve before a successful factorize");
  const SupernodalFactor L(impl_->factor);
  Eigen::VectorXd x = y;
  Eigen::VectorXd work(L.work_rows());
  L.solve_lower_transposed(x, work);
  return unpermute<Eigen::VectorXd>(impl_->factor, x);
}

std::vector<SparseCholesky::LowerColumn> SparseCholesky::solve_lower_units(
    const std::vector<int>& dofs) const {
  if (!factorized_) throw std::logic_error("SparseCholesky: solve before a successful factorize");
  for (int dof : dofs)
    if (dof < 0 || dof >= rows_) throw std::invalid_argument("SparseCholesky: DOF out of range");
  const SupernodalFactor L(impl_->factor);
  const std::vector<int>& parent = impl_->parent;
  const std::vector<int>& supernode_of = impl_->supernode_of;
  // The union of the DOF's paths, and its supernodes' rows in a compact block.
  std::vector<int> offset(parent.size(), -1);
  std::vector<int> supernodes;
  for (int dof : dofs)
    for (int s = supernode_of[impl_->position[dof]]; s >= 0 && offset[s] < 0; s = parent[s]) {
      offset[s] = 0;
      supernodes.push_back(s);
    }
  std::sort(supernodes.begin(), supernodes.end());
  int rows = 0;
  for (int s : supernodes) {
    offset[s] = rows;
    rows += L.width(s);
  }
  const auto compact_row = [&](int j) {
    const int s = supernode_of[j];
    return offset[s] + j - L.first_column(s);
  };
  RowMatrix X = RowMatrix::Zero(rows, static_cast<Eigen::Index>(dofs.size()));
  for (std::size_t i = 0; i < dofs.size(); ++i)
    X(compact_row(impl_->position[dofs[i]]), static_cast<Eigen::Index>(i)) = 1.0;
  L.solve_lower_on_paths(supernodes, offset, supernode_of, X);
  // Each column keeps its own path's entries, in ascending order.
  std::vector<LowerColumn> columns(dofs.size());
  for (std::size_t i = 0; i < dofs.size(); ++i) {
    LowerColumn& column = columns[i];
    for (int s = supernode_of[impl_->position[dofs[i]]]; s >= 0; s = parent[s]) {
      const int first = L.first_column(s), width = L.width(s);
      if (!column.runs.empty() && column.runs.back().first + column.runs.back().length == first)
        column.runs.back().length += width;
      else
        column.runs.push_back({static_cast<int>(column.index.size()), first, width});
      for (int j = first; j < first + width; ++j) {
        column.index.push_back(j);
        column.value.push_back(X(offset[s] + j - first, static_cast<Eigen::Index>(i)));
      }
    }
  }
  return columns;
}

// Two columns' paths join at the supernodes' nearest common ancestor and share
// the rest of the way to the root. The elimination tree is postordered
// (common.postorder), so a subtree's columns come just before its root: the
// shared part is the tail of both index lists, and what lies below it in
// either list belongs to disjoint subtrees, so no entry below it matches
// its counterpart at the same distance from the end. The length of the tail
// is therefore found by bisection on that match, and the product is one
// dense dot over the tails.
double SparseCholesky::LowerColumn::dot(const LowerColumn& other) const {
  const std::size_t a = index.size(), b = other.index.size();
  auto matches = [&](std::size_t p) { return index[a - p] == other.index[b - p]; };
  std::size_t shared = 0, beyond = std::min(a, b) + 1;  // matches(shared), !matches(beyond)
  while (beyond - shared > 1) {
    const std::size_t mid = (shared + beyond) / 2;
    (matches(mid) ? shared : beyond) = mid;
  }
  const auto tail = [&](const std::vector<double>& v, std::size_t n) {
    return Eigen::Map<const Eigen::VectorXd>(v.data() + n - shared,
                                             static_cast<Eigen::Index>(shared));
  };
  return tail(value, a).dot(tail(other.value, b));
}

double SparseCholesky::LowerColumn::dot(const Eigen::VectorXd& y) const {
  double sum = 0;
  for (const Run& r : runs)
    sum += Eigen::Map<const Eigen::VectorXd>(value.data() + r.position, r.length)
               .dot(y.segment(r.first, r.length));
  return sum;
}

void SparseCholesky::LowerColumn::scatter(double factor, Eigen::VectorXd& y) const {
  for (const Run& r : runs)
    y.segment(r.first, r.length) +=
        factor * Eigen::Map<const Eigen::VectorXd>(value.data() + r.position, r.length);
}

}  // namespace guideway
