// What `guideway run` adds for an EMS vehicle: ems_magnets.csv (every
// levitation magnet's gap change, current, voltage and force toward its rail
// over time), ems_guidance_magnets.csv (the same for the guidance magnets),
// and the "ems" object of summary.json (peaks against the allowed gap
// change; its "guidance" object for the guidance magnets).
#pragma once

#include <nlohmann/json.hpp>

#include "guideway/io/results_folder.hpp"
#include "guideway/results/ems_magnet_histories.hpp"

namespace guideway {

// The magnets' table, as both ems_magnets.csv and history.h5 hold it: per
// magnet its gap change (mm), current (A), voltage (V) and force toward its
// rail (kN) - the columns' names, their units, and step k's values.
struct EmsMagnetColumns {
  std::vector<std::string> names, units;
};
EmsMagnetColumns ems_magnet_columns(const EmsMagnetHistories& histories);
std::vector<double> ems_magnet_row(const EmsMagnetHistories& histories, std::size_t k);

void write_ems_magnets_csv(const ResultsFolder& folder, const EmsMagnetHistories& histories,
                           const std::string& file = "ems_magnets.csv");
nlohmann::json ems_summary_json(const EmsMagnetHistories& histories, const EmsSuspension& ems);
nlohmann::json ems_guidance_summary_json(const EmsMagnetHistories& histories,
                                         const EmsGuidance& guidance, double allowed_gap_change_m);

}  // namespace guideway
