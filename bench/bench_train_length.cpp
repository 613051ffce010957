// How the cost of an interaction run grows with the length of the train: the
// seed example's girder (examples/yamanashi_mlx01.toml) under an MLX-01 of
// 5, 20 and 100 cars at 300 km/h, strategy `direct`. For each train: the
// vehicle DOF, the set-up (reading the case, the structure, the trains in
// static equilibrium, the factorizations: everything before the first step),
// the time per step on the rigid approach (the run-in: the vehicle alone) and
// in the window (the coupled system), CPU beside wall. The run-in is cut to
// 100 m (it costs the same per step whatever its length).
//   bench_train_length [window_steps] [cars...]
#include <fmt/format.h>
#include <time.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "guideway/analysis/case_run.hpp"
#include "guideway/input/case_file.hpp"
#include "guideway/solvers/blas_threads.hpp"

namespace {

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Clock {
  double cpu = cpu_seconds(), wall = wall_seconds();
};

std::string seed_example_with_cars(int cars) {
  std::ifstream in(GUIDEWAY_SOURCE_DIR "/examples/yamanashi_mlx01.toml");
  std::stringstream text;
  text << in.rdbuf();
  // A run-in of 100 m (1.2 s at 300 km/h) instead of 16 s of running: enough
  // steps to time, and the 100-car figure in minutes rather than an hour.
  const std::string with_cars =
      std::regex_replace(text.str(), std::regex("cars = 5"), "cars = " + std::to_string(cars));
  return std::regex_replace(with_cars, std::regex("analysis = \"interaction\""),
                            "analysis = \"interaction\"\nrun_in_m = 100.0");
}

}  // namespace

int main(int argc, char** argv) {
  guideway::run_blas_on_one_thread_unless_asked();
  using namespace guideway;
  const long window_steps = argc > 1 ? std::atol(argv[1]) : 200;
  std::vector<int> trains;
  for (int a = 2; a < argc; ++a) trains.push_back(std::atoi(argv[a]));
  if (trains.empty()) trains = {5, 20, 100};
  fmt::print("seed example girder, MLX-01 at 300 km/h, direct, {} window steps\n", window_steps);
  fmt::print("{:>5} {:>6} {:>14} {:>14} {:>22} {:>22}\n", "cars", "DOF_v", "set-up cpu s",
             "set-up wall s", "run-in ms/step cpu/wall", "window ms/step cpu/wall");
  for (int cars : trains) {
    const Clock start;
    const CaseFile case_file = parse_case_text(seed_example_with_cars(cars), "bench.toml");
    RunOverrides overrides;
    overrides.compare = false;
    overrides.max_steps = window_steps;
    overrides.speed_mps = 300 / 3.6;
    // The progress callback marks the first step, the end of the run-in and
    // the end of the window.
    Clock first, run_in_end;
    long approach_steps = -1;
    overrides.progress = [&](long done, long all) {
      if (done == 1) first = Clock{};
      if (done == all - window_steps) {
        run_in_end = Clock{};
        approach_steps = done;
      }
    };
    const CaseRun run = run_case(case_file, overrides);
    const Clock end;
    const double steps_in = std::max(1L, approach_steps - 1);
    fmt::print("{:5d} {:6d} {:14.2f} {:14.2f} {:11.3f} {:10.3f} {:11.3f} {:10.3f}\n", cars,
               run.vehicle_dof, first.cpu - start.cpu, first.wall - start.wall,
               1e3 * (run_in_end.cpu - first.cpu) / steps_in,
               1e3 * (run_in_end.wall - first.wall) / steps_in,
               1e3 * (end.cpu - run_in_end.cpu) / window_steps,
               1e3 * (end.wall - run_in_end.wall) / window_steps);
    std::fflush(stdout);
  }
  return 0;
}
