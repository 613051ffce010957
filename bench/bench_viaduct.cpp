// Scale: a generated double-track viaduct of N simply supported 37.8 m
// two-cell box girders (the section of examples/yamanashi_mlx01_passing.toml,
// pin-roller bearings on every pier) with two five-car MLX-01 trains at
// 300 km/h in opposite directions, one per track, entering the viaduct's two
// ends at once. For each N: the structure DOF, the set-up (everything before
// the first step: assembly, the modes for the damping band, the trains, the
// factorization), the time per window step of `direct` and `modal`, CPU
// beside wall, and the peak resident memory so far (the spans run in
// increasing order, so each figure is that case's peak).
//   bench_viaduct [window_steps] [spans...]      (default: 200 steps; 1 3 10 30)
#include <fmt/format.h>
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cpu_wall_clock.hpp"
#include "guideway/analysis/case_run.hpp"
#include "guideway/input/case_file.hpp"
#include "guideway/solvers/blas_threads.hpp"

namespace {

using namespace guideway;
using bench::Clock;

double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;  // KiB on Linux
}

std::string viaduct_text(int spans) {
  std::ifstream in(GUIDEWAY_SOURCE_DIR "/examples/yamanashi_mlx01_passing.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string t = std::regex_replace(text.str(), std::regex("spans = 1\n"),
                                     "spans = " + std::to_string(spans) + "\n");
  // A run-in of 100 m instead of 16 s of running: the vehicle-only steps of
  // the approach are not what this bench measures.
  return std::regex_replace(t, std::regex("analysis = \"interaction\""),
                            "analysis = \"interaction\"\nrun_in_m = 100.0");
}

struct Figures {
  CaseRun run;
  Clock set_up, per_step;
};

Figures timed(const CaseFile& case_file, SolverStrategy strategy, long steps) {
  RunOverrides overrides;
  overrides.compare = false;
  overrides.strategy = strategy;
  overrides.speed_mps = 300 / 3.6;
  overrides.max_steps = steps;
  const Clock start = Clock::now();
  Clock first{}, window{};
  overrides.progress = [&](long done, long all) {
    if (done == 1) first = Clock::now();
    if (done == all - steps) window = Clock::now();
  };
  Figures f{run_case(case_file, overrides), {}, {}};
  const Clock end = Clock::now();
  f.set_up = first - start;
  const Clock spent = end - window;
  f.per_step = {spent.cpu / f.run.primary.steps, spent.wall / f.run.primary.steps};
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  guideway::run_blas_on_one_thread_unless_asked();
  const long steps = argc > 1 ? std::atol(argv[1]) : 200;
  std::vector<int> spans;
  for (int a = 2; a < argc; ++a) spans.push_back(std::atoi(argv[a]));
  if (spans.empty()) spans = {1, 3, 10, 30};
  fmt::print("double-track viaduct, two 5-car MLX-01 in opposite directions, 300 km/h, {} steps\n",
             steps);
  fmt::print("{:>5} {:>8} {:>7} | {:>21} {:>21} | {:>21} {:>21} {:>6} | {:>8}\n", "spans", "DOF",
             "shells", "direct set-up s c/w", "direct ms/step c/w", "modal set-up s c/w",
             "modal ms/step c/w", "modes", "RSS MiB");
  for (int n : spans) {
    const CaseFile case_file = parse_case_text(viaduct_text(n), "viaduct.toml");
    const Figures d = timed(case_file, SolverStrategy::direct, steps);
    const double rss_direct = peak_memory_mib();
    const Figures m = timed(case_file, SolverStrategy::modal, steps);
    fmt::print(
        "{:5d} {:8d} {:7d} | {:10.2f} {:10.2f} {:10.3f} {:10.3f} | {:10.2f} {:10.2f} {:10.3f} "
        "{:10.3f} {:6d} | {:8.0f} (direct) {:8.0f} (modal)\n",
        n, d.run.structure_dof, static_cast<int>(case_file.model.shells.size()), d.set_up.cpu,
        d.set_up.wall, 1e3 * d.per_step.cpu, 1e3 * d.per_step.wall, m.set_up.cpu, m.set_up.wall,
        1e3 * m.per_step.cpu, 1e3 * m.per_step.wall, m.run.modal_modes_used, rss_direct,
        peak_memory_mib());
    std::fflush(stdout);
  }
  return 0;
}
