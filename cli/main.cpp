// guideway: finite element dynamic analysis of maglev guideways under a
// passing maglev train. This file only wires the subcommands together.
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "guideway/solvers/blas_threads.hpp"

int main(int argc, char** argv) {
  guideway::run_blas_on_one_thread_unless_asked();
  CLI::App app{"guideway " GUIDEWAY_VERSION
               " - 3-D finite element dynamics of maglev guideways under a passing train"};
  app.require_subcommand(1);
  app.set_version_flag("--version", GUIDEWAY_VERSION);
  app.footer(guideway::cli::kExitStatusHelp);

  guideway::cli::register_check_command(app);
  guideway::cli::register_mesh_command(app);
  guideway::cli::register_modes_command(app);
  guideway::cli::register_static_command(app);
  guideway::cli::register_run_command(app);
  guideway::cli::register_sweep_command(app);
  guideway::cli::register_study_command(app);
  guideway::cli::register_roughness_command(app);
  guideway::cli::register_vehicle_command(app);
  guideway::cli::register_plot_command(app);
  guideway::cli::register_keys_command(app);
  guideway::cli::register_stability_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help) and gives its own codes
    // (105, 106, 109, ...); the program has one for every usage error.
    return app.exit(e) == 0 ? 0 : guideway::cli::kExitUsage;
  } catch (const guideway::cli::ExitStatus& e) {
    std::cerr << "guideway: " << e.what() << "\n";
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "guideway: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
