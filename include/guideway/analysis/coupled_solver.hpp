// Solution of the coupled effective system of one Newmark step (seed Eq. 10
// with K_eff = K + a0 M + a1 C):
//   [K^_b + K_p(t)   K_c(t)] [x_b]   [r_b]
//   [K_c(t)^T        K^_v  ] [x_v] = [r_v]
// K^_b = K_b + a0 M_b + a1 C_b and K^_v (which already holds the magnetic
// springs of every SCM: those off the structure ride the rigid guideway) are
// constant; K_p and K_c come from the springs on the structure. Strategies:
//  - SkylineCoupledSolver: assembles and factors the whole matrix each step
//    (the seed's scheme, Fig. 14) - the reference;
//  - WoodburyCoupledSolver: factors K^_b once and treats the moving coupling as
//    the exact low-rank change it is (Schur complement on the vehicle,
//    Woodbury identity on the springs' structure rows). Also serves the modal
//    strategy, whose K^_b is diagonal.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "guideway/analysis/active_springs.hpp"
#include "guideway/analysis/shared_structure_factor.hpp"
#include "guideway/analysis/structure_block.hpp"
#include "guideway/solvers/sparse_cholesky.hpp"

namespace guideway {

// The structure's block of the step system cannot be factored: `block_dof`
// is the first singular pivot. The solver knows only block coordinates; the
// time history, which knows the model, names the node and the DOF.
class SingularBlockError : public std::runtime_error {
 public:
  SingularBlockError(int block_dof, const std::string& what)
      : std::runtime_error(what), block_dof_(block_dof) {}
  int block_dof() const { return block_dof_; }

 private:
  int block_dof_;
};

class CoupledSolver {
 public:
  virtual ~CoupledSolver() = default;
  // K^_b = K_b + mass_factor M_b + damping_factor C_b; K^_v given (sparse: the
  // trains are chains of cars, and no strategy treats it as dense).
  virtual void prepare(const StructureBlock& block, const SparseMatrix& vehicle_effective,
                       double mass_factor, double damping_factor) = 0;
  virtual void solve(const std::vector<ActiveSpring>& springs, const Eigen::VectorXd& r_b,
                     const Eigen::VectorXd& r_v, Eigen::VectorXd& x_b, Eigen::VectorXd& x_v) = 0;
  virtual std::string name() const = 0;
};

// `reachable` lists the structure-block DOF that any spring row can touch;
// `shared` (may be null) the factors to reuse or to add to; `source` what the
// block to be prepared is built from (structure_factor_source).
std::unique_ptr<CoupledSolver> make_woodbury_solver(std::vector<int> reachable,
                                                    std::shared_ptr<SharedStructureFactor> shared,
                                                    SharedStructureFactor::Source source);
std::unique_ptr<CoupledSolver> make_skyline_solver();

}  // namespace guideway
