// The runs on one structure set-up share the direct strategy's factor of the
// step matrix whenever their time step is the same (a sweep's speeds), and
// the factor of K of their static starts and quasi-static comparisons: each
// factor is computed once, and the runs that reuse it give the very numbers
// of runs that factor for themselves.
#include <gtest/gtest.h>

#include "guideway/analysis/case_run.hpp"
#include "guideway/analysis/speed_sweep.hpp"
#include "guideway/analysis/structure_set_up.hpp"
#include "guideway/base/speed.hpp"
#include "guideway/input/case_file.hpp"
#include "study_case.hpp"

namespace guideway {
namespace {

RunOverrides at_speed(double kmh) {
  RunOverrides overrides;
  overrides.speed_mps = mps_from_kmh(kmh);
  overrides.strategy = SolverStrategy::direct;
  return overrides;
}

void expect_same_history(const TimeHistory& a, const TimeHistory& b) {
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t s = 0; s < a.values.size(); ++s) EXPECT_EQ(a.values[s], b.values[s]) << s;
}

TEST(SharedStructureFactor, RunsOnOneSetUpFactorOnceAndEqualRunsOnTheirOwn) {
  const CaseFile the_case = parse_case_text(testing::study_case_text(), "study.toml");
  const RunSettings settings = resolve_run_settings(the_case, at_speed(200));
  const StructureSetUp shared = set_up_structure(the_case, settings);
  const CaseRun first = run_case(the_case, settings, shared, at_speed(200));
  const CaseRun reusing = run_case(the_case, settings, shared, at_speed(300));
  // Two interactions and their moving-load comparisons step with one K^ and
  // start, as the quasi-static comparisons do, from one K: two factors.
  EXPECT_EQ(shared.factors->factorizations(), 2);
  ASSERT_TRUE(reusing.moving_load);

  const CaseRun alone = run_case(the_case, at_speed(300));
  expect_same_history(reusing.primary, alone.primary);
  expect_same_history(*reusing.moving_load, *alone.moving_load);
  EXPECT_GT(first.primary.values.size(), reusing.primary.values.size());  // slower, longer
}

TEST(SharedStructureFactor, ASweepWithReuseEqualsRunsOnTheirOwn) {
  const CaseFile the_case = parse_case_text(testing::study_case_text(), "study.toml");
  const std::vector<double> speeds{250, 350};
  const auto points = run_speed_sweep(the_case, speeds, 2, at_speed(speeds[0]));
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const CaseRun alone = run_case(the_case, at_speed(speeds[k]));
    expect_same_history(points[k].run.primary, alone.primary);
  }
}

TEST(SharedStructureFactor, AnotherTimeStepGetsItsOwnFactor) {
  const CaseFile the_case = parse_case_text(testing::study_case_text(), "study.toml");
  const RunSettings settings = resolve_run_settings(the_case, at_speed(300));
  const StructureSetUp shared = set_up_structure(the_case, settings);
  RunSettings finer = settings;
  finer.time_step = 0.002;
  (void)run_case(the_case, settings, shared, at_speed(300));
  const CaseRun other = run_case(the_case, finer, shared, at_speed(300));
  EXPECT_EQ(shared.factors->factorizations(), 3);  // two K^, one K
  EXPECT_DOUBLE_EQ(other.dt, 0.002);
  const CaseRun alone = run_case(the_case, finer, set_up_structure(the_case, finer), at_speed(300));
  expect_same_history(other.primary, alone.primary);
}

}  // namespace
}  // namespace guideway
