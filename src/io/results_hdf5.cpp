#include "guideway/io/results_hdf5.hpp"

#include "guideway/io/ems_run_results.hpp"
#include "guideway/io/hdf5_file.hpp"

namespace guideway {

namespace {

// One table: time, and per column its name and unit.
struct Table {
  std::string group;
  std::vector<std::string> names, units;
  std::vector<std::vector<double>> columns_of_rows;  // [step][column]
};

void write_table(Hdf5File& file, const TimeHistory& history, const Table& table) {
  const std::string group = "/" + table.group;
  file.create_group(group);
  file.write(group + "/time", {history.time.size()}, history.time);
  file.attribute(group + "/time", "units", "s");
  const std::size_t steps = table.columns_of_rows.size(), columns = table.names.size();
  std::vector<double> values;
  values.reserve(steps * columns);
  for (const std::vector<double>& row : table.columns_of_rows)
    values.insert(values.end(), row.begin(), row.end());
  file.write(group + "/values", {steps, columns}, values);
  std::vector<std::string> labels;
  for (std::size_t c = 0; c < columns; ++c) labels.push_back(table.names[c] + "_" + table.units[c]);
  file.attribute(group + "/values", "columns", labels);
  file.attribute(group + "/values", "names", table.names);
  file.attribute(group + "/values", "units", table.units);
}

Table probe_table(const std::string& group, const TimeHistory& history) {
  Table table{group, {}, {}, history.values};
  for (const HistoryChannel& channel : history.channels) {
    const std::string label = channel.label(), unit = channel.unit();
    table.names.push_back(label.substr(0, label.size() - unit.size() - 1));
    table.units.push_back(unit);
  }
  return table;
}

Table force_table(const std::string& group, const TimeHistory& history) {
  Table table{group, {}, {}, history.force_values};
  for (const ForceChannel& channel : history.force_channels) {
    table.names.push_back(channel.probe + "." + channel.component);
    table.units.push_back(channel.unit);
  }
  return table;
}

// As scm_forces.csv.gz: every spring's force, then every spring's gap change.
Table scm_table(const TimeHistory& history) {
  Table table{"scm_forces", {}, {}, {}};
  for (const TimeHistory::ContactSpring& c : history.contacts) {
    table.names.push_back(c.name + "_force");
    table.units.push_back("N");
  }
  for (const TimeHistory::ContactSpring& c : history.contacts) {
    table.names.push_back(c.name + "_gap_change");
    table.units.push_back("m");
  }
  for (std::size_t s = 0; s < history.contact_forces.size(); ++s) {
    std::vector<double> row = history.contact_forces[s];
    row.insert(row.end(), history.contact_stretches[s].begin(), history.contact_stretches[s].end());
    table.columns_of_rows.push_back(std::move(row));
  }
  return table;
}

// As ems_magnets.csv (and ems_guidance_magnets.csv).
Table ems_table(const std::string& group, const EmsMagnetHistories& h) {
  const EmsMagnetColumns columns = ems_magnet_columns(h);
  Table table{group, columns.names, columns.units, {}};
  for (std::size_t k = 0; k < h.time.size(); ++k)
    table.columns_of_rows.push_back(ems_magnet_row(h, k));
  return table;
}

}  // namespace

void write_run_hdf5(const std::filesystem::path& path, const CaseRun& run) {
  Hdf5File file(path);
  file.attribute("/", "program", "guideway " GUIDEWAY_VERSION);
  const std::pair<const char*, const TimeHistory*> histories[] = {
      {"", &run.primary},
      {"_moving_load", run.moving_load ? &*run.moving_load : nullptr},
      {"_static", run.quasi_static ? &*run.quasi_static : nullptr}};
  for (const auto& [suffix, history] : histories) {
    if (!history) continue;
    write_table(file, *history, probe_table(std::string("history") + suffix, *history));
    if (!history->force_channels.empty())
      write_table(file, *history, force_table(std::string("history_forces") + suffix, *history));
  }
  if (!run.primary.contacts.empty()) write_table(file, run.primary, scm_table(run.primary));
  if (run.ems && !run.primary.magnets.empty()) {
    write_table(file, run.primary,
                ems_table("ems_magnets", ems_magnet_histories(run.primary, *run.ems)));
    if (run.ems->guidance)
      write_table(file, run.primary,
                  ems_table("ems_guidance_magnets", ems_guidance_histories(run.primary, *run.ems)));
  }
  file.close();
}

void write_modes_hdf5(const std::filesystem::path& path, const Model& model,
                      const ModeSummary& summary) {
  Hdf5File file(path);
  file.attribute("/", "program", "guideway " GUIDEWAY_VERSION);
  file.create_group("/modes");
  const unsigned long long modes = summary.count(), nodes = model.nodes.size();
  file.write("/modes/frequency_hz", {modes}, summary.frequencies_hz);
  file.attribute("/modes/frequency_hz", "units", "Hz");
  file.write("/modes/critical_speed_kmh", {modes}, summary.critical_speeds_kmh);
  file.attribute("/modes/critical_speed_kmh", "units", "km/h");
  file.attribute("/modes/critical_speed_kmh", "bogie_spacing_m", summary.bogie_spacing_m);
  std::vector<double> shapes;
  shapes.reserve(modes * nodes * kDofPerNode);
  for (const Eigen::VectorXd& shape : summary.shapes)
    shapes.insert(shapes.end(), shape.data(), shape.data() + shape.size());
  file.write("/modes/shapes", {modes, nodes, static_cast<unsigned long long>(kDofPerNode)}, shapes);
  file.attribute("/modes/shapes", "dofs",
                 std::vector<std::string>{"ux", "uy", "uz", "rx", "ry", "rz"});
  file.attribute("/modes/shapes", "scaling", "each mode to a largest translation of 1");
  std::vector<int> ids;
  std::vector<double> coordinates;
  for (const Node& node : model.nodes) {
    ids.push_back(node.id);
    coordinates.insert(coordinates.end(), node.x.data(), node.x.data() + 3);
  }
  file.write("/modes/node_ids", ids);
  file.write("/modes/node_coordinates", {nodes, 3}, coordinates);
  file.attribute("/modes/node_coordinates", "units", "m");
  file.close();
}

}  // namespace guideway
