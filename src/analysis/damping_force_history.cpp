#include "guideway/analysis/damping_force_history.hpp"

namespace guideway {

namespace {

// C X for the symmetric C, as C^T X: Eigen then runs down C's stored
// columns, each product row one gathered sum, instead of scattering every
// entry into the result (a third faster on the seed example's C).
template <class Dense>
Dense symmetric_product(const SparseMatrix& C, const Dense& X) {
  return C.transpose() * X;
}

}  // namespace

DampingForceHistory::DampingForceHistory(const StructureBlock& block, const NewmarkBeta& newmark)
    : block_(block), newmark_(newmark) {}

void DampingForceHistory::start(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                const Eigen::VectorXd& a) {
  // One pass over C for the three products: C has K's non-zeros, megabytes
  // that would otherwise stream through the cache three times.
  using ThreeColumns = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  ThreeColumns state(q.size(), 3);
  state << q, v, a;
  const ThreeColumns products = symmetric_product(block_.C, state);
  Cq_ = products.col(0);
  Cv_ = products.col(1);
  Ca_ = products.col(2);
}

void DampingForceHistory::add_effective_load(Eigen::VectorXd& r) const {
  r += newmark_.a1() * Cq_ + newmark_.a4() * Cv_ + newmark_.a5() * Ca_;
}

void DampingForceHistory::advance(const Eigen::VectorXd& rho, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  const double a0 = newmark_.a0(), a1 = newmark_.a1();
  const double c_m = block_.c_mass, c_k = block_.c_stiffness;
  const bool other = block_.C_other.nonZeros() > 0;
  // C q = c_m M q + C_other q + c_k K q with
  // (1 + a1 c_k) K q = rho - (a0 + a1 c_m) M q - a1 C_other q, in one pass.
  Mq_.noalias() = block_.M * q;
  const double k_share = c_k / (1.0 + a1 * c_k);
  if (other) {
    Coq_.noalias() = block_.C_other * q;
    Cq_new_ = c_m * Mq_ + Coq_ + k_share * (rho - (a0 + a1 * c_m) * Mq_ - a1 * Coq_);
  } else {
    Cq_new_ = c_m * Mq_ + k_share * (rho - (a0 + a1 * c_m) * Mq_);
  }
  if (++steps_ % kProductEvery == 0) {
    // C q comes from this step's solve and carries no error from the last;
    // C q' and C q'' are formed anew, in one pass over C.
    using TwoColumns = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
    TwoColumns state(v.size(), 2);
    state << v, a;
    const TwoColumns products = symmetric_product(block_.C, state);
    Cq_.swap(Cq_new_);
    Cv_ = products.col(0);
    Ca_ = products.col(1);
    return;
  }
  // C q'' and C q' follow C q by Newmark's corrector, being linear in q.
  newmark_correct(newmark_, Cq_new_, Cq_, Cv_, Ca_);
}

void structure_step_load(const std::vector<ActiveSpring>& springs, const Eigen::VectorXd& r_b,
                         const Eigen::VectorXd& x_b, const Eigen::VectorXd& x_v,
                         Eigen::VectorXd& rho) {
  rho = r_b;
  for (const ActiveSpring& s : springs) {
    if (s.structure_row.empty() || s.stiffness == 0.0) continue;
    const double force = s.stiffness * (s.structure_row.dot(x_b) - s.vehicle_displacement(x_v));
    for (std::size_t e = 0; e < s.structure_row.index.size(); ++e)
      rho(s.structure_row.index[e]) -= force * s.structure_row.value[e];
  }
}

}  // namespace guideway
