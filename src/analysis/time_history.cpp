#include "guideway/analysis/time_history.hpp"

#include <fmt/format.h>

#include <Eigen/SparseCholesky>
#include <cmath>
#include <set>
#include <stdexcept>

#include "guideway/analysis/approach_steady_state.hpp"
#include "guideway/analysis/coupled_solver.hpp"
#include "guideway/analysis/damping_force_history.hpp"
#include "guideway/analysis/ems_contact_states.hpp"
#include "guideway/analysis/finite_state_guard.hpp"
#include "guideway/analysis/history_recorder.hpp"
#include "guideway/analysis/run_clock.hpp"
#include "guideway/analysis/step_count.hpp"
#include "guideway/analysis/subnormal_flush.hpp"

namespace guideway {

long DynamicProblem::window_steps() const {
  return static_cast<long>(steps_to_cover(t_end - t_start, dt));
}

long DynamicProblem::steps_to_run(long max_steps) const {
  return max_steps >= 0 ? std::min(window_steps(), max_steps) : window_steps();
}

long DynamicProblem::approach_steps(AnalysisKind kind) const {
  int vehicle_dof = 0;
  for (const TrainRun& run : trains) vehicle_dof += run.train.dof_count();
  return kind == AnalysisKind::interaction && vehicle_dof > 0 && run_in_s > 0
             ? static_cast<long>(steps_to_cover(run_in_s, dt))
             : 0;
}

int TimeHistory::channel(const std::string& probe, HistoryQuantity quantity) const {
  for (std::size_t c = 0; c < channels.size(); ++c)
    if (channels[c].probe == probe && channels[c].quantity == quantity) return static_cast<int>(c);
  return -1;
}

TimeStepChoice choose_time_step(double speed, double f_max, double wavelength, double spacing) {
  TimeStepChoice choice{1.0 / (20.0 * f_max),
                        fmt::format("1/(20 f_max) with f_max = {:g} Hz", f_max)};
  if (speed > 0 && wavelength > 0 && wavelength / (10.0 * speed) < choice.dt)
    choice = {wavelength / (10.0 * speed),
              fmt::format("lambda_min/(10 V) with lambda_min = {:g} m", wavelength)};
  if (speed > 0 && spacing > 0 && spacing / (4.0 * speed) < choice.dt)
    choice = {spacing / (4.0 * speed),
              fmt::format("SCM spacing/(4 V) with spacing = {:g} m", spacing)};
  return choice;
}

std::vector<TrainRun> trains_for(const DynamicProblem& problem, AnalysisKind kind) {
  std::vector<TrainRun> trains = problem.trains;
  if (kind == AnalysisKind::interaction) return trains;
  for (TrainRun& run : trains) {
    run.train.M.resize(0, 0);
    run.train.C.resize(0, 0);
    run.train.K.resize(0, 0);
    for (Contact& c : run.train.contacts) {
      c.stiffness = 0;
      c.damping = 0;
      c.row.resize(0);
    }
  }
  return trains;
}

namespace {

// The trains' matrices side by side (block diagonal), plus factor a^T a of
// every contact whose `factor` (its stiffness, or its dashpot) is not zero:
// the vehicle block of K_total (k a^T a) or of C_total (c a^T a) - the
// magnetic springs and dashpots act on the vehicle wherever the SCM is, on
// the rigid approach too. Sparse: each contact row touches one bogie.
VehicleMatrix stack(const std::vector<TrainRun>& trains, int size,
                    const VehicleMatrix TrainModel::*member,
                    double Contact::*contact_factor = nullptr) {
  std::vector<Eigen::Triplet<double>> entries;
  int offset = 0;
  for (const TrainRun& run : trains) {
    const VehicleMatrix& m = run.train.*member;
    for (int col = 0; col < m.outerSize(); ++col)
      for (VehicleMatrix::InnerIterator it(m, col); it; ++it)
        entries.emplace_back(offset + it.row(), offset + col, it.value());
    if (contact_factor)
      for (const Contact& c : run.train.contacts) {
        const double factor = c.*contact_factor;
        if (factor == 0.0 || c.row.size() == 0) continue;
        for (VehicleRow::InnerIterator i(c.row); i; ++i)
          for (VehicleRow::InnerIterator j(c.row); j; ++j)
            entries.emplace_back(offset + i.index(), offset + j.index(),
                                 factor * i.value() * j.value());
      }
    offset += run.train.dof_count();
  }
  VehicleMatrix stacked(size, size);
  stacked.setFromTriplets(entries.begin(), entries.end());
  return stacked;
}

bool has_dashpots(const std::vector<TrainRun>& trains) {
  for (const TrainRun& run : trains)
    for (const Contact& c : run.train.contacts)
      if (c.damping != 0.0) return true;
  return false;
}

StructureBlock make_block(const DynamicProblem& problem, SolverStrategy strategy) {
  const StructuralSystem& system = *problem.system;
  if (strategy == SolverStrategy::modal) {
    if (!problem.modes) throw std::logic_error("modal strategy without modes");
    return modal_structure_block(system, *problem.modes, problem.rayleigh.alpha,
                                 problem.rayleigh.beta, problem.modal_damping_ratio);
  }
  return physical_structure_block(system, problem.rayleigh.alpha, problem.rayleigh.beta);
}

std::vector<int> reachable_dofs(const DynamicProblem& problem, const StructureBlock& block) {
  if (block.modes) {
    std::vector<int> all(block.size());
    for (int k = 0; k < block.size(); ++k) all[k] = k;
    return all;
  }
  std::set<int> dofs;
  for (const LineLocator& line : problem.lines)
    for (int d : line.reachable_dofs()) dofs.insert(d);
  return {dofs.begin(), dofs.end()};
}

// A singular step matrix K + a0 M + a1 C: a DOF with neither stiffness nor
// mass (a rotation no element restrains, lumped mass without rotary
// inertia), named by node and DOF - or by mode in the modal strategy.
std::string singular_block_message(const DynamicProblem& problem, SolverStrategy solver,
                                   const StructureBlock& block, int block_dof) {
  const std::string strategy = to_string(solver);
  if (block.modes)
    return fmt::format(
        "{}: the modal step matrix is singular at mode {} (a mode without mass or stiffness); "
        "ask for fewer modes ([run] modal_modes) or use strategy = \"direct\"",
        strategy, block_dof + 1);
  const DofMap& dofs = problem.system->dofs;
  const std::string where = problem.model && block_dof >= 0 && block_dof < dofs.free_count
                                ? dofs.describe_free_dof(*problem.model, block_dof)
                                : "free DOF " + std::to_string(block_dof);
  const bool rotation =
      block_dof >= 0 && block_dof < dofs.free_count && dofs.free_local_dof[block_dof] >= 3;
  return fmt::format(
      "{}: the structure's step matrix (K + a0 M + a1 C) is singular at {}: it has neither "
      "stiffness nor mass there, the structure is a mechanism ({})",
      strategy, where,
      rotation ? "add a support, a rotational restraint or an element that gives this rotation "
                 "stiffness, or use a consistent mass"
               : "add a support or connect the node to the structure");
}

std::unique_ptr<CoupledSolver> make_solver(const DynamicProblem& problem,
                                           const TimeHistoryOptions& options,
                                           const StructureBlock& block) {
  if (options.strategy == SolverStrategy::skyline) return make_skyline_solver();
  return make_woodbury_solver(reachable_dofs(problem, block), options.structure_factor,
                              structure_factor_source(problem, block));
}

}  // namespace

// A shared factor of another structure, damping or basis is not reused.
SharedStructureFactor::Source structure_factor_source(const DynamicProblem& problem,
                                                      const StructureBlock& block) {
  SharedStructureFactor::Source source;
  source.structure = problem.system;
  source.modes = block.modes ? problem.modes : nullptr;
  source.alpha = problem.rayleigh.alpha;
  source.beta = problem.rayleigh.beta;
  source.modal_damping_ratio =
      block.modes && problem.modal_damping_ratio ? *problem.modal_damping_ratio : -1.0;
  source.rows = block.size();
  return source;
}

TimeHistory run_time_history(const DynamicProblem& problem, const TimeHistoryOptions& options) {
  RunClock clock;
  const SubnormalFlush flush;  // the decaying response must not take the slow path
  if (!problem.system) throw std::logic_error("run_time_history: no structure");
  if (!(problem.dt > 0)) throw std::invalid_argument("time step must be positive");
  if (!(problem.t_end > problem.t_start))
    throw std::invalid_argument("the analysis window is empty (t_end <= t_start)");

  // 1. The structure block and the trains as this analysis kind sees them.
  const StructureBlock block = make_block(problem, options.strategy);
  std::vector<TrainRun> trains = trains_for(problem, options.kind);
  const SpringCollector collector(block, problem.lines, problem.tracks, problem.roughness, trains);
  const int nv = collector.vehicle_dof_count();
  const VehicleMatrix M_v = stack(trains, nv, &TrainModel::M);
  // EMS magnets with controller states: static stiffness for the static
  // start, then their step form and their states (ems_contact_states.hpp).
  const VehicleMatrix K_static = stack(trains, nv, &TrainModel::K, &Contact::stiffness);
  EmsContactStates controllers(trains, problem.dt);
  const VehicleMatrix C_v = stack(trains, nv, &TrainModel::C, &Contact::damping);
  const bool dashpots = has_dashpots(trains);
  // Only magnets with states change their contacts' stiffness to the step form.
  const VehicleMatrix K_v =
      controllers.empty() ? K_static : stack(trains, nv, &TrainModel::K, &Contact::stiffness);

  // 2. The record: its channels, and the probes in the block's coordinates.
  TimeHistory history;
  history.strategy = to_string(options.strategy);
  HistoryRecorder recorder(problem, options, block, collector, trains, history);
  const bool dynamic = options.kind != AnalysisKind::quasi_static;
  const bool magnets = !controllers.empty();
  const bool record_magnets = magnets && options.record_contacts;
  if (record_magnets) controllers.name_magnets(history);

  // 3. Solvers: the Newmark step matrix, and the static one for the start.
  const NewmarkBeta newmark = NewmarkBeta::average_acceleration(problem.dt);
  const double mass_factor = dynamic ? newmark.a0() : 0.0;
  const double damping_factor = dynamic ? newmark.a1() : 0.0;
  std::unique_ptr<CoupledSolver> solver = make_solver(problem, options, block);
  controllers.check_vehicle_step_matrix(K_v + mass_factor * M_v + damping_factor * C_v,
                                        damping_factor);
  try {
    solver->prepare(block, K_v + mass_factor * M_v + damping_factor * C_v, mass_factor,
                    damping_factor);
  } catch (const SingularBlockError& e) {
    throw std::runtime_error(
        singular_block_message(problem, options.strategy, block, e.block_dof()));
  }
  // A strategy that factors at every step (skyline) finds a singular block
  // there: the same diagnosis, naming the node and the component.
  const auto solve = [&](const std::vector<ActiveSpring>& with, const Eigen::VectorXd& rhs_b,
                         const Eigen::VectorXd& rhs_v, Eigen::VectorXd& x_b, Eigen::VectorXd& x_v) {
    try {
      solver->solve(with, rhs_b, rhs_v, x_b, x_v);
    } catch (const SingularBlockError& e) {
      throw std::runtime_error(
          singular_block_message(problem, options.strategy, block, e.block_dof()));
    }
  };

  Eigen::VectorXd q_b = Eigen::VectorXd::Zero(block.size()), v_b = q_b, a_b = q_b;
  Eigen::VectorXd q_v = Eigen::VectorXd::Zero(nv), v_v = q_v, a_v = q_v;
  std::vector<ActiveSpring> springs;
  Eigen::VectorXd P_b, P_v;

  const auto record = [&](double t) {
    recorder.record(t, {q_b, v_b, a_b, q_v, v_v, a_v}, springs);
    if (record_magnets) controllers.record(history);
  };

  // 4. Initial state: static equilibrium where the run begins - at the start
  // of the run-in on the rigid approach, or of the window - so v = a = 0 is
  // consistent. The longitudinal rigid mode of a train on magnetic springs is
  // not loaded by vertical or lateral contacts; a tiny mass shift keeps the
  // static vehicle matrix regular without changing the answer.
  const long approach_steps = problem.approach_steps(options.kind);
  const double t_begin = problem.t_start - approach_steps * problem.dt;
  collector.collect(t_begin, springs);
  controllers.use_static_stiffness(springs);
  collector.loads(springs, P_b, P_v);
  if (dynamic) {
    // K_b's factor, shared with the other analyses' static starts.
    std::unique_ptr<CoupledSolver> initial =
        make_woodbury_solver(reachable_dofs(problem, block), options.structure_factor,
                             structure_factor_source(problem, block));
    try {
      initial->prepare(block, K_static + 1e-9 * M_v, 0.0, 0.0);
      initial->solve(springs, P_b, P_v, q_b, q_v);
    } catch (const SingularBlockError& e) {
      throw std::runtime_error(
          singular_block_message(problem, options.strategy, block, e.block_dof()));
    }
  } else {
    solve(springs, P_b, P_v, q_b, q_v);
  }
  controllers.start_at_rest(springs, q_b, q_v);
  // With a run-in, the trains may instead begin it as if they had always run
  // on the approach: no start transient to decay (the structure is at rest).
  if (dynamic && approach_steps > 0 && problem.steady_approach) {
    collector.collect(t_begin, springs);  // the magnets in their step form
    if (const auto steady = approach_steady_state(springs, problem.roughness, trains, M_v, C_v, K_v,
                                                  problem.dt, &controllers)) {
      q_v = steady->q;
      v_v = steady->v;
      a_v = steady->a;
      controllers.finish_steady_start(springs, q_v, v_v);
      history.steady_approach = true;
    }
  }

  // One Newmark-beta step to time t, average acceleration (seed §5; Bathe
  // Table 9.3). On the approach, while no spring reaches the structure and
  // the structure is still at rest, only the vehicle block is solved.
  Eigen::VectorXd r_b, r_v, q_b_new, q_v_new, h_v, rho_b;
  std::vector<double> spring_stiffness;  // k of each spring while k + a1 c is solved
  std::optional<Eigen::SimplicialLLT<VehicleMatrix>> approach_matrix;
  if (approach_steps > 0) approach_matrix.emplace(K_v + newmark.a0() * M_v + newmark.a1() * C_v);
  DampingForceHistory damping_forces(block, newmark);
  damping_forces.start(q_b, v_b, a_b);
  const auto newmark_step = [&](double t, bool on_approach) {
    collector.collect(t, springs);
    if (magnets) controllers.add_history_forces(springs);
    collector.loads(springs, P_b, P_v);
    bool reaches_structure = false;
    for (const ActiveSpring& s : springs) reaches_structure |= !s.structure_row.empty();
    const bool vehicle_only = on_approach && !reaches_structure;
    r_v = P_v + M_v * (newmark.a0() * q_v + newmark.a2() * v_v + newmark.a3() * a_v) +
          C_v * (newmark.a1() * q_v + newmark.a4() * v_v + newmark.a5() * a_v);
    if (!vehicle_only) {
      r_b = P_b + block.M * (newmark.a0() * q_b + newmark.a2() * v_b + newmark.a3() * a_b);
      damping_forces.add_effective_load(r_b);
    }
    if (dashpots) {
      // The dashpots (docs/theory/interaction.md §3.1): their history and
      // roughness-rate terms on the right, a1 c beside k in the step matrix.
      h_v = newmark.a1() * q_v + newmark.a4() * v_v + newmark.a5() * a_v;
      if (vehicle_only) r_b.setZero(block.size());
      collector.add_damping_terms(
          springs, {q_b, v_b, a_b, newmark.a1(), newmark.a4(), newmark.a5()}, h_v, r_b, r_v);
    }
    if (vehicle_only) {
      q_b_new = q_b;
      q_v_new = approach_matrix->solve(r_v);
    } else {
      // With dashpots, k + a1 c in the step matrix, in place (no copy of the
      // springs' rows in the step loop); k is restored for the recorded
      // contact forces once the structure's load has been taken with it.
      if (dashpots) {
        spring_stiffness.resize(springs.size());
        for (std::size_t k = 0; k < springs.size(); ++k) {
          spring_stiffness[k] = springs[k].stiffness;
          springs[k].stiffness += newmark.a1() * springs[k].damping;
        }
      }
      solve(springs, r_b, r_v, q_b_new, q_v_new);
      structure_step_load(springs, r_b, q_b_new, q_v_new, rho_b);
      if (dashpots)
        for (std::size_t k = 0; k < springs.size(); ++k) springs[k].stiffness = spring_stiffness[k];
    }
    if (!vehicle_only) {
      newmark_correct(newmark, q_b_new, q_b, v_b, a_b);
      damping_forces.advance(rho_b, q_b, v_b, a_b);
    }
    if (nv > 0) newmark_correct(newmark, q_v_new, q_v, v_v, a_v);
    if (magnets) controllers.advance(springs, q_b, v_b, q_v, v_v);
  };

  // 5. The run-in: the trains run on the rigid, rough approach until their
  // own start transients have decayed; nothing is recorded.
  // The progress counts the run-in's steps with the window's: a long train's
  // run-in can take longer than the window, and the remaining time shown must
  // include it from the first step on.
  const long steps = problem.steps_to_run(options.max_steps);
  const FiniteStateGuard guard(block, problem.system->dofs, problem.model);
  for (long n = 1; n <= approach_steps; ++n) {
    newmark_step(t_begin + n * problem.dt, true);
    guard.check(n - approach_steps, t_begin + n * problem.dt, q_b, q_v);
    if (options.progress) options.progress(n, approach_steps + steps);
  }
  guard.check(0, problem.t_start, q_b, q_v);
  record(problem.t_start);

  // 6. The window.
  clock.window_starts();
  for (long n = 1; n <= steps; ++n) {
    const double t = problem.t_start + n * problem.dt;
    if (dynamic) {
      newmark_step(t, false);
    } else {
      collector.collect(t, springs);
      collector.loads(springs, P_b, P_v);
      solve(springs, P_b, P_v, q_b, q_v);
    }
    guard.check(n, t, q_b, q_v);
    record(t);
    if (options.progress) options.progress(approach_steps + n, approach_steps + steps);
  }
  history.approach_steps = approach_steps;
  history.final_structure = block.to_physical(q_b);
  history.final_vehicle = q_v;
  clock.stamp(history, steps, problem.window_steps());
  return history;
}

}  // namespace guideway
