// The committed reference header (computed on the host by
// coop-reference-values) against the same computation in this build. On the
// host this proves the header is current; cross-built and run under
// qemu-user it proves the target reproduces the host's doubles.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <string>

#include "coop/targets/compare.hpp"
#ifdef COOP_HAVE_PLANNER
#include "coop/targets/coordinated_cycle.hpp"
#include "coop/targets/cycle_checks.hpp"
#endif
#include "coop/targets/paper_scenario.hpp"
#include "coop/targets/reference_values.hpp"

namespace {

#ifdef COOP_CROSS_TARGET
// DESIGN/issue 6: double targets reproduce the host to 1e-9 (rad, m), float
// targets to 1e-3 rad.
constexpr double kTolerance = 1e-9;
constexpr double kFloatTolerance = 1e-3;
#else
// The host generated the header: only the last printed digit may differ, and
// a float build at another optimisation level only in float rounding.
constexpr double kTolerance = 1e-15;
constexpr double kFloatTolerance = 1e-6;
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

template <typename Scalar>
void expectCycleMatches(std::size_t index,
                        const std::array<double, coop::targets::cycleValueCount()>& expected,
                        double tolerance, const char* label) {
  const coop::targets::CycleScenario scenario = coop::targets::kAllCycleScenarios[index];
  auto state = std::make_unique<coop::targets::CycleState<Scalar>>();
  coop::targets::prepareCycle(scenario, *state);
  NoProbe probe;
  const coop::targets::CycleStatus st = coop::targets::runCycle(*state, probe);
  ASSERT_TRUE(st.ok()) << coop::toString(st.local) << " / " << coop::toString(st.agree) << " / "
                       << coop::toString(st.group);
  constexpr std::size_t kValues = coop::targets::cycleValueCount();
  double values[kValues];
  coop::targets::flattenCycle(*state, values);
  const double diff = coop::targets::maxAbsDifference(values, expected.data(), kValues);
  // The joints of a phase whose reference settled (isSettledJointValue).
  double settled = 0.0;
  for (std::size_t k = 0; k < kValues; ++k) {
    if (coop::targets::isSettledJointValue<Scalar>(k, expected.data())) {
      settled = std::max(settled, coop::targets::maxAbsDifference(&values[k], &expected[k], 1));
    }
  }
  std::printf("cycle %s (%s): max |this build - host reference| = %.3g, settled joints %.3g\n",
              coop::targets::toString(scenario), label, diff, settled);
  EXPECT_TRUE(coop::targets::jointsInsideLimits(*state));
#ifdef COOP_CROSS_TARGET
  // Another machine: rounding moves where an unsettled loop stops.
  EXPECT_LE(settled, tolerance) << "regenerate reference_values.hpp with coop-reference-values";
#else
  // The host generated the header: every value to its last printed digit.
  EXPECT_LE(diff, tolerance) << "regenerate reference_values.hpp with coop-reference-values";
#endif
}

TEST_P(CycleReference, CoordinatedCycleMatchesTheHostComputation) {
  expectCycleMatches<double>(GetParam(), coop::targets::reference::kCycleValues[GetParam()],
                             kTolerance, "double");
}

// The float planner (the M4F's) against the host's float run.
TEST_P(CycleReference, FloatCycleMatchesTheHostFloatComputation) {
  expectCycleMatches<float>(GetParam(), coop::targets::reference::kCycleValuesFloat[GetParam()],
                            kFloatTolerance, "float");
}

INSTANTIATE_TEST_SUITE_P(Scenarios, CycleReference,
                         ::testing::Range<std::size_t>(0, coop::targets::kCycleScenarioCount),
                         [](const ::testing::TestParamInfo<std::size_t>& param) {
                           return std::string(coop::targets::toString(
                               coop::targets::kAllCycleScenarios[param.param]));
                         });
#endif

}  // namespace
