// The committed reference header (computed on the host by
// coop-reference-values) against the same computation in this build. On the
// host this proves the header is current; cross-built and run under
// qemu-user it proves the target reproduces the host's doubles.

#include <gtest/gtest.h>

#include <cstdio>

#include "coop/targets/compare.hpp"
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

}  // namespace
