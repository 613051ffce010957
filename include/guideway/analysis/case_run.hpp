// A whole dynamic run of a case, told as one story (after MFEM's ex1): the
// run's settings with the command line's overrides; the structure, its modes
// and damping (independent of the speed); the trains at their speed with
// their static SCM forces; the window and the time step; the run's size; the
// roughness on every sidewall; the probes; then the chosen analysis, the
// quasi-static one for the dynamic amplification factors (DAF), and the
// moving-load one beside an interaction analysis for comparison.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "guideway/analysis/case_definition.hpp"
#include "guideway/analysis/damping_policy.hpp"
#include "guideway/analysis/run_size.hpp"
#include "guideway/analysis/structure_set_up.hpp"
#include "guideway/analysis/time_history.hpp"

namespace guideway {

struct RunOverrides {
  std::optional<AnalysisKind> kind;
  std::optional<SolverStrategy> strategy;
  std::optional<double> speed_mps;
  long max_steps = -1;
  // The size a run may have (--max-memory, --max-steps); see run_size.hpp.
  RunLimits limits;
  // Also run moving-load (beside interaction) and quasi-static (for DAF).
  bool compare = true;
  // With compare: the moving-load comparison too (a sweep's table, of peaks
  // and DAF, does not use it).
  bool moving_load_comparison = true;
  // Keep about this many frames of the displacement field (0: none).
  int frame_count = 0;
  // Progress of the main analysis: (steps done, steps in all).
  std::function<void(long, long)> progress;
};

struct CarProbes {
  std::string name;  // "train1.car1"
  int train = 0;
  // Acceleration channels of the floor points (front, centre, rear) in the
  // primary history.
  std::vector<int> vertical_columns;
  std::vector<int> lateral_columns;
};

struct CaseRun {
  RunSettings settings;  // as resolved (overrides applied)
  double speed_mps = 0;  // of the first train
  double dt = 0;
  std::string dt_reason;
  double t_start = 0, t_end = 0;
  double run_in_m = 0;     // of the trains on the rigid approach before the window
  double clearance_m = 0;  // the SCMs' gap change limit (0 without a vehicle)
  DampingPlan damping;     // Rayleigh or modal, the band and every computed mode's ratio
  std::vector<double> structure_frequencies_hz;  // modes computed for damping / modal
  int modal_modes_used = 0;
  std::vector<std::string> structure_probes;  // probe names, in channel order
  std::vector<ProbeSpec> probes;              // the same probes: role, span
  std::vector<CarProbes> cars;
  double bogie_spacing_m = 0;  // for Eq. 11 (0 without a vehicle)
  // An interaction of an EMS vehicle: its suspension, for the magnets'
  // results (results/ems_magnet_histories).
  std::optional<EmsSuspension> ems;
  TimeHistory primary;
  std::optional<TimeHistory> moving_load;
  std::optional<TimeHistory> quasi_static;
  int structure_dof = 0;
  int vehicle_dof = 0;
  // Animation frames (RunOverrides::frame_count): nodal displacements, 6 per
  // node, and the SCM positions.
  struct Frame {
    double time = 0;
    Eigen::VectorXd nodal;
    std::vector<Eigen::Vector3d> contacts;
  };
  std::vector<Frame> frames;
};

// The case's run settings with the overrides applied, checked against the
// case: a vehicle needs a speed and a track, something must move, modal
// damping needs the modal strategy. Without a vehicle nothing interacts: the
// run becomes a moving-load analysis. Throws InputError at the case's place.
RunSettings resolve_run_settings(const CaseDefinition& the_case, const RunOverrides& overrides);

// What a run of the case would do, found by the steps run_case takes up to
// its first time step (the settings resolved, the trains at their speeds on
// the assembled structure, the window, the run-in, the time step and why),
// and the probes' rows and the run's size checked as run_case checks them,
// without the modes, the damping or any time step (`guideway check`).
struct RunPlan {
  RunSettings settings;          // as resolved (overrides applied)
  std::vector<TrainRun> trains;  // at their speeds, vehicles and force sets
  double speed_mps = 0;          // of the first train
  double dt = 0;
  std::string dt_reason;
  double t_start = 0, t_end = 0;  // the window
  double run_in_m = 0;            // of the first train (interaction)
  long run_in_steps = 0;          // on the rigid approach, before the window
  long window_steps = 0;          // the window's, as summary.json "steps" of a whole run
  int structure_dof = 0;
  int vehicle_dof = 0;
  double bogie_spacing_m = 0;     // for Eq. 11 (0 without a vehicle)
  std::vector<ProbeSpec> probes;  // the displacement probes (the case's or the defaults)
  int force_channels = 0;         // of the force and stress probes
  RunSize size;                   // before the roughness's samples (checked as run does)
};
RunPlan plan_run(const CaseDefinition& the_case, const RunOverrides& overrides = {});

// Throws InputError for bad input, std::runtime_error for numerical failures.
CaseRun run_case(const CaseDefinition& the_case, const RunOverrides& overrides = {});
// The same on a structure set up before (a sweep's, shared by its speeds)
// with the settings it was set up for.
CaseRun run_case(const CaseDefinition& the_case, const RunSettings& settings,
                 const StructureSetUp& structure, const RunOverrides& overrides);

}  // namespace guideway
