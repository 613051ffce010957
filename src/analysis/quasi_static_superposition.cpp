#include "guideway/analysis/quasi_static_superposition.hpp"

#include <cmath>
#include <stdexcept>

#include "guideway/analysis/active_springs.hpp"
#include "guideway/analysis/run_clock.hpp"
#include "guideway/analysis/static_analysis.hpp"

namespace guideway {

namespace {

SparseCholesky factor_structure(const DynamicProblem& problem, const SparseMatrix& K) {
  if (problem.model)
    return factor_stiffness(*problem.model, problem.system->dofs, K, "quasi-static");
  SparseCholesky factor;
  if (const auto failed = factor.factorize(K))
    throw MechanismError("quasi-static: the stiffness is singular at free DOF " +
                         std::to_string(*failed));
  return factor;
}

}  // namespace

TimeHistory quasi_static_by_superposition(const DynamicProblem& problem, long max_steps,
                                          const std::shared_ptr<SharedStructureFactor>& factors) {
  RunClock clock;
  if (!problem.system) throw std::logic_error("quasi_static_by_superposition: no structure");
  if (!(problem.dt > 0)) throw std::invalid_argument("time step must be positive");
  if (!(problem.t_end > problem.t_start))
    throw std::invalid_argument("the analysis window is empty (t_end <= t_start)");
  const StructureBlock block =
      physical_structure_block(*problem.system, problem.rayleigh.alpha, problem.rayleigh.beta);
  const std::vector<TrainRun> trains = trains_for(problem, AnalysisKind::quasi_static);
  const SpringCollector collector(block, problem.lines, problem.tracks, problem.roughness, trains);
  const SharedStructureFactor::Source source = structure_factor_source(problem, block);
  const auto factorize = [&] {
    return std::shared_ptr<const SparseCholesky>(
        std::make_shared<SparseCholesky>(factor_structure(problem, block.K)));
  };
  const std::shared_ptr<const SparseCholesky> shared_factor =
      factors ? factors->factor(source, factorize) : factorize();
  const SparseCholesky& factor = *shared_factor;

  // The influence lines: column p of K^-1 [p_1^T ... p_n^T], the
  // displacement probes first, then the force probes' rows (force_recorder.hpp:
  // each a row in the block's coordinates dotted with q_b, so linear too).
  const int probes = static_cast<int>(problem.structure_probes.size());
  const int forces = static_cast<int>(problem.force_probes.size());
  Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(block.size(), probes + forces);
  const auto add_column = [&rows](const SparseRow& row, int column) {
    for (std::size_t e = 0; e < row.index.size(); ++e) rows(row.index[e], column) += row.value[e];
  };
  for (int p = 0; p < probes; ++p) add_column(problem.structure_probes[p].row, p);
  for (int f = 0; f < forces; ++f)
    add_column(block.project(problem.force_probes[f].row), probes + f);
  const Eigen::MatrixXd influence = factor.solve(rows);

  TimeHistory history;
  history.strategy = to_string(SolverStrategy::direct);
  for (const StructureProbe& p : problem.structure_probes)
    history.channels.push_back({p.name, HistoryQuantity::displacement});
  history.peaks.assign(history.channels.size(), {});
  for (const ForceProbe& f : problem.force_probes) history.force_channels.push_back(f.channel);
  history.force_peaks.assign(forces, {});
  history.peak_force_variation.assign(trains.size(), 0.0);

  // P_b = sum over the contacts of (-F_s - k G) n^T (k = 0 here: the static
  // forces alone), so p . q = sum (-F_s) n . influence_p.
  const long steps = problem.steps_to_run(max_steps);
  std::vector<ActiveSpring> springs;
  Eigen::RowVectorXd values(probes + forces);
  clock.window_starts();
  for (long n = 0; n <= steps; ++n) {
    const double t = problem.t_start + n * problem.dt;
    collector.collect(t, springs);
    values.setZero();
    for (const ActiveSpring& s : springs) {
      if (s.structure_row.empty()) continue;
      const double load = -s.static_force - s.stiffness * s.roughness;
      for (std::size_t e = 0; e < s.structure_row.index.size(); ++e)
        values += (load * s.structure_row.value[e]) * influence.row(s.structure_row.index[e]);
    }
    std::vector<double> row(values.data(), values.data() + probes);
    for (int c = 0; c < probes; ++c) {
      if (!std::isfinite(row[c]))
        throw std::runtime_error("quasi-static: probe " + history.channels[c].probe +
                                 " is not finite at t = " + std::to_string(t) + " s");
      history.peaks[c].record(row[c], t, n == 0);
    }
    history.time.push_back(t);
    history.values.push_back(std::move(row));
    if (forces > 0) {
      std::vector<double> force_row(values.data() + probes, values.data() + probes + forces);
      for (int f = 0; f < forces; ++f) history.force_peaks[f].record(force_row[f], t, n == 0);
      history.force_values.push_back(std::move(force_row));
    }
  }
  // The final state, for checks: one solve at the last position.
  Eigen::VectorXd P_b, P_v;
  collector.loads(springs, P_b, P_v);
  history.final_structure = factor.solve(P_b);
  history.final_vehicle = Eigen::VectorXd::Zero(collector.vehicle_dof_count());
  clock.stamp(history, steps, problem.window_steps());
  return history;
}

}  // namespace guideway
