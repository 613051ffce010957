// The structure block's damping forces C q, C q' and C q'' carried from one
// Newmark step to the next, so that a step's effective load needs no product
// with C. On a shell model C = alpha M + beta K + C_d has the non-zeros of K
// and its product costs about a third of the step's solve pair (and evicts
// the factor from the cache); the lumped M costs a fiftieth of it.
//
// After the step's solve, K^ q = rho with K^ = K + a0 M + a1 C the block's
// step matrix and rho its right-hand side less the coupled springs' forces
// (structure_step_load). With C = c_m M + c_k K + C_o (StructureBlock):
//   (1 + a1 c_k) K q = rho - (a0 + a1 c_m) M q - a1 C_o q,
//   C q = c_m M q + c_k K q + C_o q,
// and C q', C q'' follow by Newmark's corrector (Bathe, Finite Element
// Procedures, Table 9.3), which is linear and so holds for the products.
// Two products with the cheap M and C_o replace the one with C.
#pragma once

#include <vector>

#include "guideway/analysis/active_springs.hpp"
#include "guideway/analysis/newmark.hpp"
#include "guideway/analysis/structure_block.hpp"

namespace guideway {

class DampingForceHistory {
 public:
  DampingForceHistory(const StructureBlock& block, const NewmarkBeta& newmark);
  // C q, C q', C q'' of the state the steps start from (products, once).
  void start(const Eigen::VectorXd& q, const Eigen::VectorXd& v, const Eigen::VectorXd& a);
  // r += C (a1 q + a4 q' + a5 q''), the damping part of the effective load.
  void add_effective_load(Eigen::VectorXd& r) const;
  // The step solved K^ q = rho and Newmark's corrector gave v and a: carry
  // the products to the new state, C q' and C q'' formed anew every
  // kProductEvery steps.
  void advance(const Eigen::VectorXd& rho, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
               const Eigen::VectorXd& a);

  // The carried C q' and C q'' differ from the formed ones by round-off,
  // which the corrector neither damps nor amplifies (its spurious root is
  // -1), so it would add up over a long run; C q is formed from each step's
  // solve and does not drift. With C q' and C q'' formed every 8th step, the
  // structure's accelerations of skyline and direct agree to 6.1e-10 of
  // their peak on the damped-contact test beam (7.1e-10 with all three
  // formed) and its displacements to 1.5e-11.
  static constexpr long kProductEvery = 8;

 private:
  const StructureBlock& block_;
  NewmarkBeta newmark_;
  Eigen::VectorXd Cq_, Cv_, Ca_;
  Eigen::VectorXd Mq_, Coq_, Cq_new_;  // a step's products, kept to spare allocations
  long steps_ = 0;
};

// K^_b x_b from the solution of a coupled step: the structure's right-hand
// side r_b less the coupled springs' forces on it, the springs' step
// stiffness k being what the solve used,
//   K^_b x_b = r_b - sum_i k_i n_i^T (n_i x_b - sign_i a_i x_v).
// Written into rho, whose storage is kept from step to step.
void structure_step_load(const std::vector<ActiveSpring>& springs, const Eigen::VectorXd& r_b,
                         const Eigen::VectorXd& x_b, const Eigen::VectorXd& x_v,
                         Eigen::VectorXd& rho);

}  // namespace guideway
