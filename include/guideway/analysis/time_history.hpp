// The time-stepping story of the coupled analysis (seed §5): build the
// structure block, stack the trains, then for every step collect the springs
// at their new positions, form the Newmark effective load, solve the coupled
// system and record the probes. The three analysis kinds (analysis_kind.hpp)
// share it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "guideway/analysis/active_springs.hpp"
#include "guideway/analysis/analysis_kind.hpp"
#include "guideway/analysis/force_probe.hpp"
#include "guideway/analysis/newmark.hpp"
#include "guideway/analysis/shared_structure_factor.hpp"
#include "guideway/analysis/time_history_record.hpp"
#include "guideway/assemble/assembler.hpp"
#include "guideway/assemble/rayleigh.hpp"

namespace guideway {

struct StructureBlock;  // structure_block.hpp

struct StructureProbe {
  std::string name;  // e.g. "deck.midspan.uz"
  SparseRow row;     // over the free DOF
};

struct VehicleProbe {
  std::string name;  // e.g. "train1.car1.floor_front.z"
  int train = 0;
  VehicleRow row;  // over that train's DOF
};

// What is run: the structure, the trains on their tracks, the roughness,
// the probes and the window. How it is run: TimeHistoryOptions.
struct DynamicProblem {
  const StructuralSystem* system = nullptr;
  const Model* model = nullptr;  // names the DOF in errors (may be null)
  std::vector<double> node_x;    // X of every node (the stations of the structure's DOF)
  RayleighCoefficients rayleigh;
  // Modal damping of the modal strategy (every mode this ratio), instead of
  // the Rayleigh terms.
  std::optional<double> modal_damping_ratio;
  std::vector<LineLocator> lines;
  std::vector<TrackLines> tracks;
  std::vector<LineRoughness> roughness;  // one per line
  std::vector<TrainRun> trains;
  std::vector<StructureProbe> structure_probes;
  std::vector<VehicleProbe> vehicle_probes;
  // Forces and stresses recorded from the structure's displacements.
  std::vector<ForceProbe> force_probes;
  const ModalResult* modes = nullptr;  // for the modal strategy
  double t_start = 0, t_end = 0, dt = 0;
  // Interaction: seconds the trains run on the rigid, rough approach before
  // t_start (rounded up to whole steps), so their start transients decay
  // before the window; not recorded.
  double run_in_s = 0;
  // The run-in begins in the steady state of the vehicle's response to the
  // approach's roughness (approach_steady_state.hpp), not at rest.
  bool steady_approach = false;

  // Steps of the whole window (steps_to_cover).
  long window_steps() const;
  // The window's steps a run takes: all, or the first max_steps (>= 0).
  long steps_to_run(long max_steps) const;
  // Steps of the run-in (steps_to_cover): an interaction analysis of trains
  // with DOF runs them; otherwise none.
  long approach_steps(AnalysisKind kind) const;
};

struct TimeHistoryOptions {
  AnalysisKind kind = AnalysisKind::interaction;
  SolverStrategy strategy = SolverStrategy::direct;
  long max_steps = -1;  // stop early after this many steps (-1: run the window)
  // Keep the structure's whole displacement field every `frame_stride` steps
  // (0: never), for animations.
  int frame_stride = 0;
  // Interaction: keep every SCM spring's force and stretch at every step.
  bool record_contacts = true;
  // Called after every step with (steps done, steps in all); may be empty.
  std::function<void(long, long)> progress;
  // The direct strategy's factors of the step matrix, shared with the other
  // analyses on the same structure (the moving-load comparison of an
  // interaction, the other runs of a sweep): the first one to need a factor
  // computes it, the next reuse it. May be empty.
  std::shared_ptr<SharedStructureFactor> structure_factor;
};

TimeHistory run_time_history(const DynamicProblem& problem, const TimeHistoryOptions& options = {});

// What a structure block of `problem` is built from, the key of its shared
// factors (shared_structure_factor.hpp): the structure, its damping and, for
// a modal block, the basis, and the block's rows; the step's factors are the
// caller's.
SharedStructureFactor::Source structure_factor_source(const DynamicProblem& problem,
                                                      const StructureBlock& block);

// The trains as an analysis kind sees them: for the moving-load and
// quasi-static analyses only their static contact forces remain.
std::vector<TrainRun> trains_for(const DynamicProblem& problem, AnalysisKind kind);

// The time step (seed §5 leaves it open): the smallest of 1/(20 f_max) for
// the highest frequency of interest, lambda_min / (10 V) for the shortest
// roughness wavelength, and scm_spacing / (4 V), so every wave and every SCM
// passage is resolved by enough steps.
struct TimeStepChoice {
  double dt = 0;
  std::string reason;
};
TimeStepChoice choose_time_step(double speed_mps, double highest_frequency_hz,
                                double shortest_wavelength_m, double contact_spacing_m);

}  // namespace guideway
