// Test image 1: robot 1's forward kinematics, points of interest and object
// Jacobian at the ready pose, computed on the target in COOP_TARGET_SCALAR and
// compared with the host's double values. Exit status 0 when within tolerance.

#include <cstddef>
#include <cstdint>

#include "console.hpp"
#include "coop/targets/compare.hpp"
#include "coop/targets/paper_scenario.hpp"
#include "coop/targets/reference_values.hpp"
#include "markers.hpp"
#include "startup.hpp"

namespace {

using Scalar = COOP_TARGET_SCALAR;
using Sample = coop::targets::KinematicsSample<Scalar>;
// Double reproduces the host to rounding; float carries ~1e-7 relative error.
constexpr double kTolerance = sizeof(Scalar) == sizeof(double) ? 1e-12 : 1e-5;

Sample g_sample;  // static: the image's RAM figure shows the data size
double g_values[Sample::kValueCount];

}  // namespace

int imageMain() {
  using coop::cortexm::console;
  // Measured (check_count_modes.sh compares the two counting modes on it).
  coop::cortexm::beginSegment("ready_pose", "kinematics");
  coop::targets::computeKinematicsSample(g_sample);
  coop::cortexm::endSegment();
  coop::targets::flatten(g_sample, g_values);
  const auto& expected = coop::targets::reference::kKinematicsSample;
  static_assert(expected.size() == Sample::kValueCount, "reference header out of date");
  const double diff =
      coop::targets::maxAbsDifference(g_values, expected.data(), Sample::kValueCount);

  console()
      .text("kinematics image, scalar = ")
      .text(sizeof(Scalar) == 8 ? "double" : "float")
      .newline();
  console().text("tcp position [m]: ");
  for (int i = 0; i < 3; ++i) console().fixed(g_values[i], 9).text(" ");
  console().newline();
  for (std::size_t i = 0; i < coop::kAllPois.size(); ++i) {
    console().text(coop::toString(coop::kAllPois[i])).text(" [m]: ");
    for (std::size_t k = 0; k < 3; ++k) console().fixed(g_values[12 + 3 * i + k], 9).text(" ");
    console().newline();
  }
  console().text("J_obj row 0: ");
  for (std::size_t k = 0; k < 7; ++k) console().fixed(g_values[24 + k], 9).text(" ");
  console().newline();
  console()
      .text("max |target - host| = ")
      .scientific(diff, 3)
      .text(" (tolerance ")
      .scientific(kTolerance, 1)
      .text(")")
      .newline();
  coop::cortexm::printStackFigures();
  const bool ok = diff <= kTolerance;
  console().text(ok ? "PASS" : "FAIL").newline();
  return ok ? 0 : 1;
}
