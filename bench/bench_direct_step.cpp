// The `direct` strategy's step against its floor, one triangular solve pair
// with the factor of K^_b = K + a0 M + a1 C (the same block, the same step),
// and a whole run of the interaction with its comparisons against the
// interaction alone. Two cases:
//  - box girder: the seed example's girder meshed finer over the webs
//    (web_rows = 5) under one moving force of 200 kN along the inner sidewall
//    at 300 km/h, 1000 steps of 1 ms (moving-load analysis: no vehicle);
//  - the seed example (examples/yamanashi_mlx01.toml) at 300 km/h, the
//    five-car MLX-01's interaction.
// Every figure with CPU time (the process's) beside wall time; the skyline
// strategy is timed over its first few steps for the skyline/direct ratio.
//   bench_direct_step [skyline_steps]
#include <fmt/format.h>
#include <time.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cpu_wall_clock.hpp"
#include "guideway/analysis/case_run.hpp"
#include "guideway/analysis/newmark.hpp"
#include "guideway/analysis/structure_block.hpp"
#include "guideway/analysis/structure_set_up.hpp"
#include "guideway/input/case_file.hpp"
#include "guideway/solvers/blas_threads.hpp"
#include "guideway/solvers/sparse_cholesky.hpp"

namespace {

using namespace guideway;
using bench::Clock;

std::string seed_text() {
  std::ifstream in(GUIDEWAY_SOURCE_DIR "/examples/yamanashi_mlx01.toml");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The girder with finer webs, no vehicle, one moving force, 1000 steps of 1 ms.
std::string box_girder_text() {
  std::string text = std::regex_replace(seed_text(), std::regex("web_rows = 3 "), "web_rows = 5 ");
  const auto vehicle = text.find("[vehicle]"), roughness = text.find("[roughness]");
  text.erase(vehicle, roughness - vehicle);
  text = std::regex_replace(text, std::regex("analysis = \"interaction\""),
                            "analysis = \"moving-load\"\ntime_step = 0.001\ntail_s = 0.6");
  return text +
         "\n[[moving_loads]]\nname = \"P\"\nline = \"t1.inner\"\nspeed_kmh = 300.0\n"
         "forces = [[0.0, 0.0, 0.0, -2.0e5]]\n";
}

// Per-step time of the window: the progress callback stamps every step, and
// the window's steps are the last ones (the run-in's come first); the first
// window step is left out (it may fetch columns the others reuse). And the
// whole run_case.
struct Timed {
  CaseRun run;
  Clock per_step, whole;
};

Timed timed_run(const CaseFile& case_file, RunOverrides overrides, long steps) {
  overrides.max_steps = steps;
  std::vector<Clock> stamps;
  const Clock start = Clock::now();
  overrides.progress = [&](long, long) { stamps.push_back(Clock::now()); };
  Timed t{run_case(case_file, overrides), {}, {}};
  t.whole = Clock::now() - start;
  const long window = t.run.primary.steps;
  if (window >= 2 && static_cast<long>(stamps.size()) >= window)
    t.per_step = (stamps.back() - stamps[stamps.size() - window]).per(window - 1.0);
  return t;
}

// One solve pair with the factor of the run's K^_b, timed over `repeats`.
Clock solve_floor(const CaseFile& case_file, const RunOverrides& overrides, double dt,
                  int repeats) {
  const RunSettings settings = resolve_run_settings(case_file, overrides);
  const StructureSetUp structure = set_up_structure(case_file, settings);
  const StructureBlock block = physical_structure_block(
      structure.system, structure.damping.rayleigh.alpha, structure.damping.rayleigh.beta);
  const NewmarkBeta newmark = NewmarkBeta::average_acceleration(dt);
  SparseMatrix effective = block.K + newmark.a0() * block.M + newmark.a1() * block.C;
  effective.makeCompressed();
  SparseCholesky factor;
  if (factor.factorize(effective)) throw std::runtime_error("floor: singular K^_b");
  std::mt19937_64 random(1);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd r(block.size());
  for (Eigen::Index i = 0; i < r.size(); ++i) r(i) = u(random);
  double sink = 0;
  const Clock start = Clock::now();
  for (int k = 0; k < repeats; ++k) sink += factor.solve(r)(k % r.size());
  const Clock spent = Clock::now() - start;
  if (sink == 12345.678) fmt::print(" ");  // keep the solves
  return spent.per(repeats);
}

void print_pair(const std::string& what, const Clock& c) {
  fmt::print("  {:<44} {:9.3f} ms cpu {:9.3f} ms wall\n", what, 1e3 * c.cpu, 1e3 * c.wall);
}

}  // namespace

int main(int argc, char** argv) {
  guideway::run_blas_on_one_thread_unless_asked();
  const long skyline_steps = argc > 1 ? std::atol(argv[1]) : 3;
  // Box girder under a moving force.
  {
    const CaseFile box = parse_case_text(box_girder_text(), "box_girder.toml");
    RunOverrides overrides;
    overrides.compare = false;
    overrides.strategy = SolverStrategy::direct;
    const Timed direct = timed_run(box, overrides, 1000);
    const Clock floor = solve_floor(box, overrides, direct.run.dt, 300);
    fmt::print(
        "box girder: {} shells, {} structure DOF, moving force at 300 km/h, {} steps of {} s\n",
        box.model.shells.size(), direct.run.structure_dof, direct.run.primary.steps, direct.run.dt);
    print_pair("direct, per step", direct.per_step);
    print_pair("floor: one solve pair with K^_b's factor", floor);
    fmt::print("  direct / floor: {:.2f} (cpu) {:.2f} (wall)\n", direct.per_step.cpu / floor.cpu,
               direct.per_step.wall / floor.wall);
  }
  // The seed example's interaction.
  {
    const CaseFile seed = read_case_file(GUIDEWAY_SOURCE_DIR "/examples/yamanashi_mlx01.toml");
    RunOverrides overrides;
    overrides.speed_mps = 300 / 3.6;
    overrides.compare = false;
    overrides.strategy = SolverStrategy::direct;
    const Timed direct = timed_run(seed, overrides, -1);
    const Clock floor = solve_floor(seed, overrides, direct.run.dt, 300);
    fmt::print(
        "seed example: {} structure DOF, {} vehicle DOF, 300 km/h, {} window steps of {} s\n",
        direct.run.structure_dof, direct.run.vehicle_dof, direct.run.primary.steps, direct.run.dt);
    print_pair("direct, per window step", direct.per_step);
    print_pair("floor: one solve pair with K^_b's factor", floor);
    fmt::print("  direct / floor: {:.2f} (cpu) {:.2f} (wall)\n", direct.per_step.cpu / floor.cpu,
               direct.per_step.wall / floor.wall);

    RunOverrides sky = overrides;
    sky.strategy = SolverStrategy::skyline;
    const Timed skyline = timed_run(seed, sky, skyline_steps);
    print_pair(fmt::format("skyline, per step (first {})", skyline_steps), skyline.per_step);
    fmt::print("  skyline / direct: {:.1f} (cpu) {:.1f} (wall)\n",
               skyline.per_step.cpu / direct.per_step.cpu,
               skyline.per_step.wall / direct.per_step.wall);

    RunOverrides with_comparisons = overrides;
    with_comparisons.compare = true;
    const Timed whole = timed_run(seed, with_comparisons, -1);
    print_pair("interaction alone, whole run_case", direct.whole);
    print_pair("with moving-load and quasi-static comparisons", whole.whole);
    fmt::print("  whole run / interaction: {:.2f} (cpu) {:.2f} (wall)\n",
               whole.whole.cpu / direct.whole.cpu, whole.whole.wall / direct.whole.wall);
  }
  return 0;
}
