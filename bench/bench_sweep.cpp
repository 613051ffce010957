// The seed's speed sweep (examples/yamanashi_mlx01.toml, 100-600 km/h every
// 10 km/h: 51 runs) as `guideway sweep` runs it - one structure set-up, the
// runs spread over the threads, the factors of the step matrix shared, no
// moving-load comparison - with `direct`, with `modal` (the case's 60
// modes) and with `modal` below a cut-off frequency; CPU time beside wall
// time, and each modal sweep's largest difference from the direct one per
// quantity (over the speeds, relative to the direct sweep's largest value).
//   bench_sweep [speeds] [jobs] [cutoff_hz]      (default: 100:600:10 2 50)
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cpu_wall_clock.hpp"
#include "guideway/analysis/speed_sweep.hpp"
#include "guideway/input/case_file.hpp"
#include "guideway/results/sweep_table.hpp"
#include "guideway/solvers/blas_threads.hpp"

namespace {

using namespace guideway;
using bench::Clock;

struct TimedSweep {
  SweepTable table;
  Clock spent;
  int modes = 0;  // of the modal basis (0 for direct)
};

TimedSweep timed_sweep(const CaseFile& case_file, const std::vector<double>& speeds, int jobs,
                       SolverStrategy strategy) {
  RunOverrides overrides;
  overrides.strategy = strategy;
  overrides.moving_load_comparison = false;
  const Clock start = Clock::now();
  const std::vector<SweepPoint> points = run_speed_sweep(case_file, speeds, jobs, overrides);
  const Clock spent = Clock::now() - start;
  return {sweep_table(points), spent, points.front().run.modal_modes_used};
}

// Per column: max over speeds |modal - direct| / max over speeds |direct|.
void print_differences(const SweepTable& direct, const SweepTable& modal) {
  for (std::size_t c = 1; c + 1 < direct.columns.size(); ++c) {
    double largest = 0, worst = 0;
    for (std::size_t r = 0; r < direct.rows.size(); ++r) {
      const double d = direct.rows[r][c], m = modal.rows[r][c];
      if (!std::isfinite(d) || !std::isfinite(m)) continue;
      largest = std::max(largest, std::abs(d));
      worst = std::max(worst, std::abs(m - d));
    }
    if (largest > 0) fmt::print("    {:<48} {:9.2e}\n", direct.columns[c], worst / largest);
  }
}

}  // namespace

int main(int argc, char** argv) {
  guideway::run_blas_on_one_thread_unless_asked();
  const std::vector<double> speeds = parse_speed_list(argc > 1 ? argv[1] : "100:600:10");
  const int jobs = argc > 2 ? std::atoi(argv[2]) : 2;
  const double cutoff_hz = argc > 3 ? std::atof(argv[3]) : 50.0;
  CaseFile seed = read_case_file(GUIDEWAY_SOURCE_DIR "/examples/yamanashi_mlx01.toml");
  fmt::print("seed sweep: {} speeds from {} to {} km/h, {} jobs\n", speeds.size(), speeds.front(),
             speeds.back(), jobs);
  const TimedSweep direct = timed_sweep(seed, speeds, jobs, SolverStrategy::direct);
  fmt::print("  direct                       {:8.1f} s cpu {:8.1f} s wall\n", direct.spent.cpu,
             direct.spent.wall);
  const TimedSweep modal = timed_sweep(seed, speeds, jobs, SolverStrategy::modal);
  fmt::print("  modal, {} modes              {:8.1f} s cpu {:8.1f} s wall\n", modal.modes,
             modal.spent.cpu, modal.spent.wall);
  print_differences(direct.table, modal.table);
  seed.run.modal_cutoff_hz = cutoff_hz;
  const TimedSweep cut = timed_sweep(seed, speeds, jobs, SolverStrategy::modal);
  fmt::print("  modal, the {} modes below {} Hz {:8.1f} s cpu {:8.1f} s wall\n", cut.modes,
             cutoff_hz, cut.spent.cpu, cut.spent.wall);
  print_differences(direct.table, cut.table);
  return 0;
}
