// guideway static CASE.toml --out DIR: linear static analysis under the
// case's nodal loads; for models with shells also their stress resultants.
#include <fmt/format.h>

#include "commands.hpp"
#include "guideway/analysis/static_analysis.hpp"
#include "guideway/input/case_file.hpp"
#include "guideway/io/csv_table.hpp"
#include "guideway/io/json_file.hpp"
#include "guideway/io/results_folder.hpp"
#include "guideway/results/shell_resultant_field.hpp"

namespace guideway::cli {

namespace {

struct StaticOptions {
  std::string case_path;
  std::string out = "results/static";
  bool force = false;
};

void run_static(const StaticOptions& options) {
  const CaseFile case_file = read_case_file(options.case_path);
  ResultsFolder folder(options.out, options.force);
  const Model& model = case_file.model;
  const StructuralSystem system = assemble_structure(model);
  const StaticResult result = solve_static(model, system);

  CsvTable table(folder.file("displacements.csv"),
                 {"node", "ux_m", "uy_m", "uz_m", "rx_rad", "ry_rad", "rz_rad"});
  double largest = 0;
  int largest_node = 0;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const auto u = result.nodal_displacements.segment<6>(6 * n);
    table.row(std::to_string(model.nodes[n].id), {u(0), u(1), u(2), u(3), u(4), u(5)});
    if (u.head<3>().norm() > largest) {
      largest = u.head<3>().norm();
      largest_node = model.nodes[n].id;
    }
  }
  nlohmann::json summary;
  summary["analysis"] = "static";
  summary["nodes"] = model.nodes.size();
  summary["free_dof"] = system.dofs.free_count;
  summary["max_displacement_m"] = largest;
  summary["max_displacement_node"] = largest_node;
  write_json(folder.file("summary.json"), summary);
  table.close();  // complete on disk before the folder is moved into place
  if (!model.shells.empty()) {
    const std::vector<ShellResultants> resultants =
        model_shell_resultants(model, result.nodal_displacements);
    write_shell_resultants_csv(folder.file("shell_resultants.csv"), model, resultants);
    write_shell_resultants_vtu(folder.file("shell_resultants.vtu"), model,
                               result.nodal_displacements, resultants);
  }
  folder.commit();
  fmt::print("static: {} free DOF, largest displacement {:.6e} m at node {}\n",
             system.dofs.free_count, largest, largest_node);
  fmt::print("wrote {}/displacements.csv{} and summary.json\n", options.out,
             model.shells.empty() ? "" : ", shell_resultants.csv, shell_resultants.vtu");
}

}  // namespace

void register_static_command(CLI::App& app) {
  auto options = std::make_shared<StaticOptions>();
  CLI::App* command = app.add_subcommand(
      "static",
      "Linear static analysis under the case's nodal loads (shells: also N, M, Q).\n"
      "Example: guideway static examples/portal_frame.toml --out results/static");
  command->add_option("case", options->case_path, "case file (TOML)")->required();
  command->add_option("--out", options->out, "results folder")->capture_default_str();
  command->add_flag("--force", options->force, "replace an existing results folder");
  command->callback([options] { run_static(*options); });
}

}  // namespace guideway::cli
