// guideway sweep CASE.toml --speeds 100:600:10 [--jobs N]: the case at every
// speed, DAF and peaks against speed in sweep.csv, with the critical speeds of
// seed Eq. 11 from the structure's modes.
#include <fmt/format.h>

#include <unistd.h>
#include <cstdio>

#include "commands.hpp"
#include "guideway/analysis/speed_sweep.hpp"
#include "guideway/io/results_folder.hpp"
#include "guideway/io/sweep_results.hpp"

namespace guideway::cli {

namespace {

struct SweepOptions {
  std::string case_path;
  std::vector<std::string> settings;  // --set KEY=VALUE
  std::string speeds = "100:600:10";
  std::string out = "results/sweep";
  std::string analysis;
  std::string strategy;
  int jobs = 1;
  bool force = false;
  bool quiet = false;
  RunLimitOptions limits;
};

void run_sweep(const SweepOptions& options) {
  const CaseFile case_file = read_case_file(options.case_path, case_settings(options.settings));
  print_case_warnings(case_file);
  const std::vector<double> speeds = parse_speed_list(options.speeds);
  ResultsFolder folder(options.out, options.force, {options.case_path});
  RunOverrides overrides;
  if (!options.analysis.empty()) overrides.kind = parse_analysis_kind(options.analysis);
  if (!options.strategy.empty()) overrides.strategy = parse_strategy(options.strategy);
  overrides.limits = run_limits(options.limits, options.jobs);
  // The sweep's table holds the analysis' peaks and DAF (the quasi-static
  // comparison's, by superposition): the moving-load comparison of each run
  // would be computed for nothing.
  overrides.moving_load_comparison = false;
  const bool terminal = isatty(fileno(stderr));
  const auto progress = [&](int done, int total) {
    if (options.quiet) return;
    if (terminal)
      fmt::print(stderr, "\rsweep: {}/{} speeds", done, total);
    else
      fmt::print(stderr, "sweep: {}/{} speeds\n", done, total);
  };
  const std::vector<SweepPoint> points =
      run_speed_sweep(case_file, speeds, options.jobs, overrides, progress);
  if (terminal && !options.quiet) fmt::print(stderr, "\n");

  const std::vector<double> invalid = write_sweep_results(folder, points, options.jobs);
  if (!invalid.empty() && !options.quiet)
    fmt::print(stderr,
               "guideway: warning: at {} of {} speeds the magnet springs left their valid range "
               "(sweep.csv column \"valid\" = 0): those rows are not physical results\n",
               invalid.size(), points.size());
  folder.commit();
  if (!options.quiet)
    fmt::print("wrote {}/sweep.csv ({} speeds) and sweep.json\n", options.out, speeds.size());
}

}  // namespace

void register_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* command = app.add_subcommand(
      "sweep",
      "Runs the case at every speed of a list: DAF and peaks against speed.\n"
      "Example: guideway sweep examples/yamanashi_mlx01.toml --speeds 100:600:10 --jobs 2");
  command->add_option("case", options->case_path, "case file (TOML)")->required();
  add_case_settings_option(command, options->settings);
  command->add_option("--speeds", options->speeds, "first:last:step or a comma list, km/h")
      ->check(speed_list())
      ->capture_default_str();
  command->add_option("--jobs", options->jobs, "worker threads")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  command->add_option("--out", options->out, "results folder")->capture_default_str();
  command->add_option("--analysis", options->analysis, "interaction | moving-load | static")
      ->check(CLI::IsMember({"interaction", "moving-load", "static"}));
  command->add_option("--strategy", options->strategy, "skyline | direct | modal")
      ->check(CLI::IsMember({"skyline", "direct", "modal"}));
  add_run_limit_options(command, options->limits);
  command->add_flag("--force", options->force, "replace an existing results folder");
  command->add_flag("--quiet", options->quiet, "no progress lines");
  command->callback([options] { run_sweep(*options); });
}

}  // namespace guideway::cli
