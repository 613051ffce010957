// The quasi-static comparison (AnalysisKind::quasi_static, the reference of
// the DAF) by superposition: K q = P(t) is linear in the loads, so a probe's
// value p . q(t) = (K^-1 p^T) . P(t). One solve per probe (its influence
// line over the structure), then at every position of the trains a dot
// product of each contact's interpolation row with the influence lines -
// instead of a solve with K per step. Equal to run_time_history's
// quasi-static history to round-off (a test computes both).
#pragma once

#include "guideway/analysis/time_history.hpp"

namespace guideway {

// Structure probes only (the channels of a quasi-static history); `max_steps`
// as TimeHistoryOptions::max_steps. The final state is solved once, at the
// last position. `factors` (may be null): K's factor shared with the other
// analyses on the structure (their static starts factor the same K).
TimeHistory quasi_static_by_superposition(
    const DynamicProblem& problem, long max_steps = -1,
    const std::shared_ptr<SharedStructureFactor>& factors = nullptr);

}  // namespace guideway
