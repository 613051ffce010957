#include "guideway/io/ems_run_results.hpp"

#include "guideway/io/csv_table.hpp"

namespace guideway {

EmsMagnetColumns ems_magnet_columns(const EmsMagnetHistories& h) {
  EmsMagnetColumns columns;
  for (const std::string& name : h.names)
    for (const auto& [quantity, unit] :
         {std::pair{"gap_change", "mm"}, {"current", "a"}, {"voltage", "v"}, {"force", "kn"}}) {
      columns.names.push_back(name + "." + quantity);
      columns.units.push_back(unit);
    }
  return columns;
}

std::vector<double> ems_magnet_row(const EmsMagnetHistories& h, std::size_t k) {
  std::vector<double> row;
  row.reserve(4 * h.names.size());
  for (std::size_t j = 0; j < h.names.size(); ++j) {
    row.push_back(1e3 * h.gap_change(k, j));
    row.push_back(h.points[j].current_a + h.current(k, j));
    row.push_back(h.voltage(k, j));
    row.push_back(1e-3 * h.force(k, j));
  }
  return row;
}

void write_ems_magnets_csv(const ResultsFolder& folder, const EmsMagnetHistories& h,
                           const std::string& file) {
  const EmsMagnetColumns magnets = ems_magnet_columns(h);
  std::vector<std::string> columns = {"time_s"};
  for (std::size_t c = 0; c < magnets.names.size(); ++c)
    columns.push_back(magnets.names[c] + "_" + magnets.units[c]);
  CsvTable table(folder.file(file), columns);
  for (std::size_t k = 0; k < h.time.size(); ++k) {
    std::vector<double> row = {h.time[k]};
    const std::vector<double> values = ems_magnet_row(h, k);
    row.insert(row.end(), values.begin(), values.end());
    table.row(row);
  }
  table.close();
}

nlohmann::json ems_summary_json(const EmsMagnetHistories& h, const EmsSuspension& ems) {
  return {{"magnets", h.names.size()},
          {"nominal_gap_m", ems.magnet.nominal_gap_m},
          {"allowed_gap_change_m", ems.allowed_gap_change_m},
          {"peak_gap_change_m", h.peak_gap_change_m},
          {"gap_change_within_limit", h.peak_gap_change_m <= ems.allowed_gap_change_m},
          {"peak_current_change_a", h.peak_current_change_a},
          {"peak_current_a", h.peak_current_a},
          {"peak_voltage_v", h.peak_voltage_v},
          {"drive", std::string(ems_drive_name(ems.controller.drive))},
          {"kp", ems.controller.kp},
          {"kd", ems.controller.kd},
          {"ki", ems.controller.ki},
          {"filter_time_s", ems.controller.filter_time_s},
          {"delay_s", ems.controller.delay_s},
          {"pade_order", ems.controller.pade_order}};
}

nlohmann::json ems_guidance_summary_json(const EmsMagnetHistories& h, const EmsGuidance& g,
                                         double allowed_gap_change_m) {
  return {{"magnets", h.names.size()},
          {"nominal_gap_m", g.magnet.nominal_gap_m},
          {"bias_force_n", g.bias_force_n},
          {"peak_gap_change_m", h.peak_gap_change_m},
          {"gap_change_within_limit", h.peak_gap_change_m <= allowed_gap_change_m},
          {"peak_current_change_a", h.peak_current_change_a},
          {"peak_current_a", h.peak_current_a},
          {"peak_voltage_v", h.peak_voltage_v},
          {"kp", g.controller.kp},
          {"kd", g.controller.kd}};
}

}  // namespace guideway
