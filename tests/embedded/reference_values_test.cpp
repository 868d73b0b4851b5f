// The committed reference header (computed on the host by
// coop-reference-values) against the same computation in this build. On the
// host this proves the header is current; cross-built and run under
// qemu-user it proves the target reproduces the host's doubles.

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "coop/targets/compare.hpp"
#ifdef COOP_HAVE_PLANNER
#include "coop/targets/coordinated_cycle.hpp"
#endif
#include "coop/targets/paper_scenario.hpp"
#include "coop/targets/reference_values.hpp"

namespace {

#ifdef COOP_CROSS_TARGET
// DESIGN/issue 6: double targets reproduce the host to 1e-9 (rad, m).
constexpr double kTolerance = 1e-9;
#else
// The host generated the header: only the last printed digit may differ.
constexpr double kTolerance = 1e-15;
#endif

TEST(ReferenceValues, KinematicsSampleMatchesTheHostComputation) {
  using Sample = coop::targets::KinematicsSample<double>;
  Sample sample;
  coop::targets::computeKinematicsSample(sample);
  double values[Sample::kValueCount];
  coop::targets::flatten(sample, values);
  const auto& expected = coop::targets::reference::kKinematicsSample;
  ASSERT_EQ(expected.size(), Sample::kValueCount)
      << "regenerate reference_values.hpp with coop-reference-values";
  const double diff = coop::targets::maxAbsDifference(values, expected.data(), Sample::kValueCount);
  std::printf("kinematics sample: max |this build - host reference| = %.3g\n", diff);
  EXPECT_LE(diff, kTolerance) << "regenerate reference_values.hpp with coop-reference-values";
}

#ifdef COOP_HAVE_PLANNER
struct NoProbe {
  void begin() {}
  void end() {}
};

class CycleReference : public ::testing::TestWithParam<std::size_t> {};

TEST_P(CycleReference, CoordinatedCycleMatchesTheHostComputation) {
  const std::size_t index = GetParam();
  const coop::targets::CycleScenario scenario = coop::targets::kAllCycleScenarios[index];
  auto state = std::make_unique<coop::targets::CycleState<double>>();
  coop::targets::prepareCycle(scenario, *state);
  NoProbe probe;
  const coop::targets::CycleStatus st = coop::targets::runCycle(*state, probe);
  ASSERT_TRUE(st.ok()) << coop::toString(st.local) << " / " << coop::toString(st.agree) << " / "
                       << coop::toString(st.group);
  constexpr std::size_t kValues = coop::targets::cycleValueCount();
  double values[kValues];
  coop::targets::flattenCycle(*state, values);
  const auto& expected = coop::targets::reference::kCycleValues[index];
  ASSERT_EQ(expected.size(), kValues)
      << "regenerate reference_values.hpp with coop-reference-values";
  const double diff = coop::targets::maxAbsDifference(values, expected.data(), kValues);
  std::printf("cycle %s: max |this build - host reference| = %.3g\n",
              coop::targets::toString(scenario), diff);
  EXPECT_LE(diff, kTolerance) << "regenerate reference_values.hpp with coop-reference-values";
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CycleReference,
                         ::testing::Range<std::size_t>(0, coop::targets::kCycleScenarioCount),
                         [](const ::testing::TestParamInfo<std::size_t>& param) {
                           return std::string(coop::targets::toString(
                               coop::targets::kAllCycleScenarios[param.param]));
                         });
#endif

}  // namespace
