#include "guideway/analysis/finite_state_guard.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace guideway {

namespace {
std::optional<Eigen::Index> first_non_finite(const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) return i;
  return std::nullopt;
}

constexpr const char* kLikelyCause =
    "likely causes: loads or masses so large that the state overflows, a spring or "
    "stiffness orders of magnitude beyond the rest, or a mechanism (an unsupported part); "
    "check the loads, the forces of the moving loads and the supports";
}  // namespace

FiniteStateGuard::FiniteStateGuard(const StructureBlock& block, const DofMap& dofs,
                                   const Model* model)
    : block_(block), dofs_(dofs), model_(model) {}

std::string FiniteStateGuard::describe_structure(const Eigen::VectorXd& q_b) const {
  // Modal coordinates are named by the physical DOF they turn into first.
  const Eigen::VectorXd physical = block_.modes ? block_.to_physical(q_b) : q_b;
  const auto dof = first_non_finite(physical);
  if (!dof) return "a modal coordinate";
  const int free_dof = static_cast<int>(*dof);
  if (model_) return dofs_.describe_free_dof(*model_, free_dof);
  return fmt::format("free DOF {}", free_dof);
}

void FiniteStateGuard::check(long step, double time, const Eigen::VectorXd& q_b,
                             const Eigen::VectorXd& q_v) const {
  // x * 0 is 0 for a finite x and nan for an infinite or nan one, so the sum
  // is 0 exactly when every entry is finite: one vectorised pass, without
  // the overflow a sum of squares could meet.
  const auto finite = [](const Eigen::VectorXd& x) { return (x.array() * 0.0).sum() == 0.0; };
  const bool structure_ok = finite(q_b);
  if (structure_ok && finite(q_v)) return;
  const std::string where = !structure_ok ? "the structure at " + describe_structure(q_b)
                                          : fmt::format("the vehicle at its DOF {}",
                                                        static_cast<long>(*first_non_finite(q_v)));
  throw std::runtime_error(fmt::format(
      "the time history became non-finite (nan or inf) at step {} (t = {:.6g} s): first at {}; "
      "no results are written ({})",
      step, time, where, kLikelyCause));
}

}  // namespace guideway
