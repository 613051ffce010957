#include "guideway/analysis/case_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "guideway/analysis/coupled_solver.hpp"
#include "guideway/analysis/ems_contact_states.hpp"
#include "guideway/analysis/force_recovery.hpp"
#include "guideway/analysis/quasi_static_superposition.hpp"
#include "guideway/analysis/step_count.hpp"
#include "guideway/analysis/train_set_up.hpp"
#include "guideway/analysis/train_speed.hpp"

namespace guideway {

namespace {

// The structure as the coupled analysis sees it: damping, modes, the model's
// beam lines and tracks (no roughness yet).
DynamicProblem structure_problem(const Model& model, const StructuralSystem& system) {
  DynamicProblem problem;
  problem.system = &system;
  problem.model = &model;
  for (const Node& node : model.nodes) problem.node_x.push_back(node.x.x());
  for (const BeamLine& line : model.lines) problem.lines.emplace_back(model, system.dofs, line);
  problem.tracks = track_lines(model, problem.lines);
  problem.roughness.resize(problem.lines.size());
  return problem;
}

// The same with the structure's damping and modes.
DynamicProblem structure_problem(const Model& model, const StructureSetUp& structure) {
  DynamicProblem problem = structure_problem(model, structure.system);
  problem.rayleigh = structure.damping.rayleigh;
  if (structure.damping.model == DampingModel::modal)
    problem.modal_damping_ratio = structure.damping.ratio;
  problem.modes = structure.modes ? &*structure.modes : nullptr;
  return problem;
}

// Smallest spacing between contacts of a train along its length.
double contact_spacing(const TrainModel& train) {
  std::vector<double> x;
  for (const Contact& c : train.contacts) x.push_back(c.x_in_train);
  std::sort(x.begin(), x.end());
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < x.size(); ++i)
    if (x[i] - x[i - 1] > 1e-9) spacing = std::min(spacing, x[i] - x[i - 1]);
  return std::isfinite(spacing) ? spacing : 0.0;
}

// When the run begins (t_begin, before the window by the run-in) and what the
// time step must resolve.
struct RunWindow {
  double t_begin = 0;
  double fastest_mps = 0;
  double contact_spacing_m = 0;  // the shortest of any train (0: none)
  double run_in_m = 0;           // of the first train
};

// The window: from the first arrival until the last contact has left, and the
// tail. The run-in (interaction): every train runs run_in_m on the rigid,
// rough approach before its first SCM reaches the structure.
RunWindow set_window(const RunSettings& settings, DynamicProblem& problem) {
  RunWindow window;
  double t_start = std::numeric_limits<double>::infinity(), t_end = -t_start;
  double spacing = std::numeric_limits<double>::infinity();
  for (const TrainRun& run : problem.trains) {
    const TrackLines& track = problem.tracks.at(run.track);
    const double length = run.train.front_x() - run.train.rear_x();
    t_start = std::min(t_start, run.entry_time_s);
    t_end =
        std::max(t_end, run.entry_time_s + (track.end_x - track.start_x + length) / run.speed_mps);
    window.fastest_mps = std::max(window.fastest_mps, run.speed_mps);
    const double s = contact_spacing(run.train);
    if (s > 0) spacing = std::min(spacing, s);
  }
  window.contact_spacing_m = std::isfinite(spacing) ? spacing : 0.0;
  problem.t_start = t_start;
  problem.t_end = t_end + settings.tail_s;
  window.t_begin = t_start;
  if (settings.kind == AnalysisKind::interaction)
    for (const TrainRun& run : problem.trains) {
      if (run.train.dof_count() == 0) continue;
      const double run_in_m = settings.run_in_m.value_or(kDefaultRunInSeconds * run.speed_mps);
      window.t_begin = std::min(window.t_begin, run.entry_time_s - run_in_m / run.speed_mps);
      if (&run == &problem.trains.front()) window.run_in_m = run_in_m;
    }
  problem.run_in_s = t_start - window.t_begin;
  problem.steady_approach = settings.steady_approach;
  return window;
}

// The time step: given, or from the speeds, the roughness grid and the SCM spacing.
TimeStepChoice run_time_step(const RunSettings& settings, const RoughnessSettings& roughness,
                             const RunWindow& window) {
  if (settings.time_step) return {*settings.time_step, "given in [run] time_step"};
  const double wavelength = roughness.is_none() ? 0.0 : 1.0 / roughness.grid.gamma_max;
  return choose_time_step(window.fastest_mps, settings.highest_frequency_hz, wavelength,
                          window.contact_spacing_m);
}

// The case's probes, or by default the generator's mid-span points of the
// deck and the sidewalls.
std::vector<ProbeSpec> probe_specs(const Model& model, const RunSettings& settings) {
  if (!settings.probes.empty()) return settings.probes;
  std::vector<ProbeSpec> specs;
  for (const auto& [name, nodes] : model.node_sets) {
    if (!model.part_of(name).midspan || nodes.empty()) continue;
    ProbeSpec spec;
    spec.name = name;
    spec.node = nodes.front();
    spec.role = model.role_of(name);
    if (const Span* span = model.span_at(model.nodes[spec.node].x.x()))
      spec.span_m = span->length();
    specs.push_back(spec);
  }
  return specs;
}

std::vector<StructureProbe> structure_probes(const DofMap& dofs,
                                             const std::vector<ProbeSpec>& specs) {
  std::vector<StructureProbe> probes;
  const Eigen::SparseMatrix<double, Eigen::RowMajor> rows(dofs.T);
  for (const ProbeSpec& spec : specs) {
    StructureProbe probe{spec.name + "." + std::string(dof_name(spec.dof)), {}};
    const int full = kDofPerNode * spec.node + spec.dof;
    for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(rows, full); it; ++it)
      probe.row.add(static_cast<int>(it.col()), it.value());
    probes.push_back(probe);
  }
  return probes;
}

// The force and stress probes' rows (force_recovery.hpp); a place that does
// not fit the model is an error at the probe's table.
std::vector<ForceProbe> force_probes(const Model& model, const DofMap& dofs,
                                     const std::vector<ForceProbeSpec>& specs) {
  std::vector<ForceProbe> probes;
  for (const ForceProbeSpec& spec : specs) {
    try {
      for (ForceProbe& probe : force_probe_rows(model, dofs, spec))
        probes.push_back(std::move(probe));
    } catch (const std::invalid_argument& e) {
      spec.place.fail(e.what());
    }
  }
  return probes;
}

// What the run's size depends on, before anything big is allocated or stepped.
RunSizeInput run_size_input(const RunSettings& settings, const DynamicProblem& problem,
                            const TrainSetUp& trains, const TimeStepChoice& step,
                            const RunOverrides& overrides) {
  RunSizeInput size;
  size.run_in_s = problem.run_in_s;
  size.window_s = problem.t_end - problem.t_start;
  size.dt = step.dt;
  size.dt_source = step.reason;
  size.step_cap = overrides.max_steps;
  size.structure_dof = problem.system->dofs.free_count;
  size.structure_nonzeros = problem.system->K.nonZeros();
  size.node_count = static_cast<int>(problem.node_x.size());
  size.vehicle_dof = trains.vehicle_dof;
  for (const TrainRun& run : problem.trains)
    size.contacts += static_cast<int>(run.train.contacts.size());
  size.history_columns = 3 * static_cast<int>(problem.structure_probes.size()) +
                         static_cast<int>(problem.force_probes.size());
  if (settings.kind == AnalysisKind::interaction)
    size.history_columns += 2 * static_cast<int>(problem.vehicle_probes.size());
  if (overrides.compare)
    size.analyses += (settings.kind == AnalysisKind::interaction ? 1 : 0) +
                     (settings.kind != AnalysisKind::quasi_static ? 1 : 0);
  size.frame_count = overrides.frame_count;
  return size;
}

// Roughness on every line over all the stations a contact visits in the run,
// a little beyond, once the profiles' samples are known to fit.
void lay_roughness(const RoughnessSettings& roughness, double t_begin, RunSizeInput& size,
                   const RunLimits& limits, DynamicProblem& problem) {
  if (roughness.is_none()) return;
  double lowest = std::numeric_limits<double>::infinity(), highest = -lowest;
  for (const TrainRun& run : problem.trains) {
    const TrackLines& track = problem.tracks.at(run.track);
    const double arrival = run.direction > 0 ? track.start_x : track.end_x;
    const double front_x = run.train.front_x();
    for (const Contact& contact : run.train.contacts)
      for (double t : {t_begin, problem.t_end}) {
        const double x = run.station(contact, arrival, t, front_x);
        lowest = std::min(lowest, x);
        highest = std::max(highest, x);
      }
  }
  std::vector<SidewallExtent> extents;
  // Samples on a grid anchored at X = 0, so a profile's values on the
  // structure do not depend on how far the approach reaches.
  const double grid = roughness.sample_spacing;
  for (const LineLocator& line : problem.lines)
    extents.push_back({line.name(),
                       grid * std::floor((std::min(lowest, line.start_x()) - 10.0) / grid),
                       std::max(highest, line.end_x()) + 10.0});
  for (const SidewallExtent& e : extents)
    size.roughness_samples += 2.0 * (e.s_end - e.s_begin) / grid;
  size.roughness_spacing = grid;
  check_run_size(size, estimate_run_size(size), limits);
  const auto profiles = build_sidewall_roughness(roughness, extents);
  for (std::size_t l = 0; l < profiles.size(); ++l) {
    auto shared = std::make_shared<SidewallRoughness>(profiles[l]);
    problem.roughness[l].vertical = [shared](double x) { return shared->vertical.value(x); };
    problem.roughness[l].lateral = [shared](double x) { return shared->lateral.value(x); };
    problem.roughness[l].vertical_slope = [shared](double x) {
      return shared->vertical.derivative(x);
    };
    problem.roughness[l].lateral_slope = [shared](double x) {
      return shared->lateral.derivative(x);
    };
    // The harmonics behind a random profile, for the approach's steady state.
    if (!roughness.measured.count(profiles[l].line))
      for (RoughnessComponent c : {RoughnessComponent::vertical, RoughnessComponent::lateral})
        if (!roughness.psd(c).is_zero())
          (c == RoughnessComponent::vertical ? problem.roughness[l].vertical_spectrum
                                             : problem.roughness[l].lateral_spectrum) =
              std::make_shared<const SpectralProfile>(
                  sidewall_spectral_profile(roughness, profiles[l].line, c));
  }
}

// The chosen analysis, with progress and animation frames.
TimeHistoryOptions primary_options(const RunSettings& settings, const DynamicProblem& problem,
                                   const RunOverrides& overrides) {
  TimeHistoryOptions options;
  options.kind = settings.kind;
  options.strategy = settings.strategy;
  options.max_steps = overrides.max_steps;
  options.progress = overrides.progress;
  if (overrides.frame_count > 0) {
    const long steps = problem.steps_to_run(overrides.max_steps);
    options.frame_stride = static_cast<int>(std::max(1L, steps / overrides.frame_count));
  }
  return options;
}

// The carbodies' floor accelerations, found by name in the primary history.
std::vector<CarProbes> car_probes(const std::vector<CarFloor>& floors, const TimeHistory& history) {
  std::vector<CarProbes> cars;
  for (const CarFloor& floor : floors) {
    CarProbes car{floor.name, floor.train, {}, {}};
    for (const std::string& probe : floor.vertical_probes)
      car.vertical_columns.push_back(history.channel(probe, HistoryQuantity::acceleration));
    for (const std::string& probe : floor.lateral_probes)
      car.lateral_columns.push_back(history.channel(probe, HistoryQuantity::acceleration));
    cars.push_back(car);
  }
  return cars;
}

// The run apart from its histories: the settings as resolved, the speed,
// step, window, damping, probes and sizes.
CaseRun run_description(const RunSettings& settings, const StructureSetUp& structure,
                        const TrainSetUp& trains, const RunWindow& window,
                        const TimeStepChoice& step, const DynamicProblem& problem,
                        const std::vector<ProbeSpec>& probes) {
  CaseRun run;
  run.settings = settings;
  run.speed_mps = problem.trains.front().speed_mps;
  run.dt = step.dt;
  run.dt_reason = step.reason;
  run.t_start = problem.t_start;
  run.t_end = problem.t_end;
  run.run_in_m = window.run_in_m;
  run.clearance_m = trains.clearance_m;
  run.damping = structure.damping;
  run.structure_frequencies_hz = structure.frequencies_hz;
  run.modal_modes_used = structure.modal_modes_used;
  for (const StructureProbe& p : problem.structure_probes) run.structure_probes.push_back(p.name);
  run.probes = probes;
  run.bogie_spacing_m = trains.bogie_spacing_m;
  run.structure_dof = structure.system.dofs.free_count;
  run.vehicle_dof = trains.vehicle_dof;
  return run;
}

// The chosen analysis, then the comparisons: moving-load beside an
// interaction analysis, quasi-static for the DAF.
void run_analyses(const DynamicProblem& problem, const RunSettings& settings,
                  const RunOverrides& overrides, const StructureSetUp& structure, CaseRun& run) {
  // The moving-load comparison steps with the same matrix K + a0 M + a1 C as
  // the interaction, and so do the other runs on this set-up at the same time
  // step: the factor is shared.
  TimeHistoryOptions primary = primary_options(settings, problem, overrides);
  primary.structure_factor = structure.factors;
  run.primary = run_time_history(problem, primary);
  if (!overrides.compare) return;
  if (settings.kind == AnalysisKind::interaction && overrides.moving_load_comparison) {
    const SolverStrategy strategy =
        settings.strategy == SolverStrategy::skyline ? SolverStrategy::direct : settings.strategy;
    TimeHistoryOptions moving_load;
    moving_load.kind = AnalysisKind::moving_load;
    moving_load.strategy = strategy;
    moving_load.max_steps = overrides.max_steps;
    moving_load.structure_factor = primary.structure_factor;
    run.moving_load = run_time_history(problem, moving_load);
  }
  // The quasi-static comparison is linear in the loads: by superposition of
  // the probes' influence lines, not a solve per position.
  if (settings.kind != AnalysisKind::quasi_static)
    run.quasi_static =
        quasi_static_by_superposition(problem, overrides.max_steps, structure.factors);
}

}  // namespace

RunSettings resolve_run_settings(const CaseDefinition& the_case, const RunOverrides& overrides) {
  RunSettings settings = the_case.run;
  if (overrides.kind) settings.kind = *overrides.kind;
  if (overrides.strategy) settings.strategy = *overrides.strategy;
  const InputPlace& file = the_case.places.file;
  if (the_case.vehicle && !train_speed(the_case, overrides.speed_mps))
    file.fail("no train speed given",
              "set [run] speed_kmh or [vehicle] speed_kmh, or pass --speed-kmh");
  if (!the_case.vehicle && settings.moving_loads.empty())
    file.fail("nothing moves in this case", "add a [vehicle] block or [[moving_loads]]");
  if (!the_case.vehicle && settings.kind == AnalysisKind::interaction)
    settings.kind = AnalysisKind::moving_load;
  if (the_case.vehicle && the_case.model.tracks.empty())
    file.fail("the [vehicle] has no track to run on",
              "define 'tracks' (or use the [guideway] generator)");
  const bool modal =
      settings.strategy == SolverStrategy::modal && settings.kind != AnalysisKind::quasi_static;
  if (the_case.damping.model == DampingModel::modal && !modal)
    the_case.places.damping_model.fail(
        "\"modal\" needs [run] strategy = \"modal\"",
        "the full-DOF strategies (direct, skyline) use Rayleigh damping: drop model, or run "
        "the modal strategy");
  return settings;
}

RunPlan plan_run(const CaseDefinition& the_case, const RunOverrides& overrides) {
  RunPlan plan;
  plan.settings = resolve_run_settings(the_case, overrides);
  const StructuralSystem system = assemble_structure(the_case.model, {.mass = plan.settings.mass});
  DynamicProblem problem = structure_problem(the_case.model, system);
  const TrainSetUp trains =
      set_up_trains(the_case, plan.settings, overrides.speed_mps, system, problem);
  const RunWindow window = set_window(plan.settings, problem);
  const TimeStepChoice step = run_time_step(plan.settings, the_case.roughness, window);
  problem.dt = step.dt;
  plan.probes = probe_specs(the_case.model, plan.settings);
  problem.structure_probes = structure_probes(system.dofs, plan.probes);
  problem.force_probes = force_probes(the_case.model, system.dofs, plan.settings.force_probes);
  plan.force_channels = static_cast<int>(problem.force_probes.size());
  const RunSizeInput size = run_size_input(plan.settings, problem, trains, step, overrides);
  plan.size = estimate_run_size(size);
  check_run_size(size, plan.size, overrides.limits);
  plan.trains = problem.trains;
  plan.speed_mps = problem.trains.front().speed_mps;
  plan.dt = step.dt;
  plan.dt_reason = step.reason;
  plan.t_start = problem.t_start;
  plan.t_end = problem.t_end;
  plan.run_in_m = window.run_in_m;
  plan.run_in_steps = problem.approach_steps(plan.settings.kind);
  plan.window_steps = problem.window_steps();
  plan.structure_dof = system.dofs.free_count;
  plan.vehicle_dof = trains.vehicle_dof;
  plan.bogie_spacing_m = trains.bogie_spacing_m;
  return plan;
}

CaseRun run_case(const CaseDefinition& the_case, const RunOverrides& overrides) {
  const RunSettings settings = resolve_run_settings(the_case, overrides);
  return run_case(the_case, settings, set_up_structure(the_case, settings), overrides);
}

CaseRun run_case(const CaseDefinition& the_case, const RunSettings& settings,
                 const StructureSetUp& structure, const RunOverrides& overrides) {
  // 1. The structure and the trains at this speed on their tracks.
  DynamicProblem problem = structure_problem(the_case.model, structure);
  const TrainSetUp trains =
      set_up_trains(the_case, settings, overrides.speed_mps, structure.system, problem);

  // 2. The window and the time step.
  const RunWindow window = set_window(settings, problem);
  const TimeStepChoice step = run_time_step(settings, the_case.roughness, window);
  problem.dt = step.dt;

  // 3. The probes.
  const std::vector<ProbeSpec> probes = probe_specs(the_case.model, settings);
  problem.structure_probes = structure_probes(structure.system.dofs, probes);
  problem.force_probes = force_probes(the_case.model, structure.system.dofs, settings.force_probes);

  // 4. The run's size, then the roughness on every line (its samples counted).
  RunSizeInput size = run_size_input(settings, problem, trains, step, overrides);
  check_run_size(size, estimate_run_size(size), overrides.limits);
  lay_roughness(the_case.roughness, window.t_begin, size, overrides.limits, problem);

  // 5. What the run is, then its analyses.
  CaseRun run = run_description(settings, structure, trains, window, step, problem, probes);
  try {
    run_analyses(problem, settings, overrides, structure, run);
  } catch (const EmsStepStiffnessError& e) {
    the_case.vehicle->ems->place.fail(e.what(), e.hint());
  }
  if (settings.kind == AnalysisKind::interaction) run.cars = car_probes(trains.cars, run.primary);
  if (settings.kind == AnalysisKind::interaction && the_case.vehicle && the_case.vehicle->ems)
    run.ems = the_case.vehicle->ems;
  for (TimeHistory::Frame& frame : run.primary.frames)
    run.frames.push_back({frame.time, expand_to_nodes(structure.system.dofs, frame.structure),
                          std::move(frame.contacts)});
  run.primary.frames.clear();
  return run;
}

}  // namespace guideway
