// The part of a dynamic run that does not depend on the trains' speed: the
// structure assembled in free DOF, its modes (for the damping band and the
// modal strategy) and its damping. A sweep sets it up once for all speeds,
// and its runs share the factors of the step matrix.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "guideway/analysis/case_definition.hpp"
#include "guideway/analysis/damping_policy.hpp"
#include "guideway/analysis/modal_analysis.hpp"
#include "guideway/analysis/run_settings.hpp"
#include "guideway/analysis/shared_structure_factor.hpp"
#include "guideway/assemble/assembler.hpp"

namespace guideway {

struct StructureSetUp {
  StructuralSystem system;
  // Modal strategy: the modal basis (the requested count, or every mode below
  // the cut-off); otherwise the modes computed for the damping band, if any.
  std::optional<ModalResult> modes;
  DampingPlan damping;  // Rayleigh or modal, the band and every computed mode's ratio
  std::vector<double> frequencies_hz;  // every mode computed
  int modal_modes_used = 0;            // modes in the modal basis
  // The direct strategy's factors of the step matrix, shared by every run on
  // this set-up (a sweep's speeds at the same time step).
  std::shared_ptr<SharedStructureFactor> factors = std::make_shared<SharedStructureFactor>();
};

// `settings` as resolved for the run (resolve_run_settings in case_run.hpp).
StructureSetUp set_up_structure(const CaseDefinition& the_case, const RunSettings& settings);

}  // namespace guideway
