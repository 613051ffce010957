// Coupled-analysis figures on a case (default: the seed's example,
// examples/yamanashi_mlx01.toml, at 550 km/h): per-step time of each strategy,
// the whole-run wall time of `direct` and `modal`, and the peak memory.
// The skyline strategy factors the whole coupled matrix every step, so only
// its first few steps are timed (its cost does not depend on where the SCMs
// are: the structure's profile dominates).
//   bench_interaction [CASE.toml] [speed_kmh] [skyline_steps]
#include <fmt/format.h>
#include <sys/resource.h>

#include <cstdlib>
#include <string>

#include "guideway/analysis/case_run.hpp"
#include "guideway/input/case_file.hpp"
#include "guideway/solvers/blas_threads.hpp"

namespace {

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // ru_maxrss is in KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  guideway::run_blas_on_one_thread_unless_asked();
  using namespace guideway;
  const std::string path =
      argc > 1 ? argv[1] : GUIDEWAY_SOURCE_DIR "/examples/yamanashi_mlx01.toml";
  const double speed_kmh = argc > 2 ? std::atof(argv[2]) : 550.0;
  const long skyline_steps = argc > 3 ? std::atol(argv[3]) : 3;
  const CaseFile case_file = read_case_file(path);

  RunOverrides base;
  base.speed_mps = speed_kmh / 3.6;
  base.compare = false;
  fmt::print("case {} at {:.0f} km/h\n", path, speed_kmh);

  RunOverrides direct = base;
  direct.strategy = SolverStrategy::direct;
  const CaseRun d = run_case(case_file, direct);
  fmt::print("structure {} DOF, vehicle {} DOF, {} steps of {:.4g} s\n", d.structure_dof,
             d.vehicle_dof, d.primary.steps, d.dt);
  fmt::print("direct : {:8.3f} ms/step, whole run {:7.2f} s (peak memory so far {:.0f} MiB)\n",
             1e3 * d.primary.seconds_per_step, d.primary.wall_seconds, peak_memory_mib());

  RunOverrides modal = base;
  modal.strategy = SolverStrategy::modal;
  const CaseRun m = run_case(case_file, modal);
  fmt::print("modal  : {:8.3f} ms/step, whole run {:7.2f} s with {} modes\n",
             1e3 * m.primary.seconds_per_step, m.primary.wall_seconds, m.modal_modes_used);

  RunOverrides skyline = base;
  skyline.strategy = SolverStrategy::skyline;
  skyline.max_steps = skyline_steps;
  const CaseRun s = run_case(case_file, skyline);
  fmt::print("skyline: {:8.3f} ms/step over its first {} steps\n", 1e3 * s.primary.seconds_per_step,
             s.primary.steps);
  fmt::print("direct is {:.1f}x faster per step than skyline\n",
             s.primary.seconds_per_step / d.primary.seconds_per_step);
  fmt::print("peak memory {:.0f} MiB\n", peak_memory_mib());
  return 0;
}
