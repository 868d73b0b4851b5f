// Test image 1: robot 1's forward kinematics, points of interest and object
// Jacobian at the ready pose, computed on the target in COOP_TARGET_SCALAR for
// the arm COOP_TARGET_MODEL and compared with the host's double values (the
// Panda's, the only ones committed); for another model the object Jacobian is
// compared with central differences of the forward kinematics on the target.
// Exit status 0 when within tolerance.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "console.hpp"
#include "coop/targets/compare.hpp"
#include "coop/targets/paper_scenario.hpp"
#include "coop/targets/reference_values.hpp"
#include "markers.hpp"
#include "startup.hpp"

namespace {

using Scalar = COOP_TARGET_SCALAR;
using Model = COOP_TARGET_MODEL;
using Sample = coop::targets::KinematicsSample<Scalar, Model>;
constexpr bool kIsDouble = sizeof(Scalar) == sizeof(double);
constexpr bool kHasReference = std::is_same_v<Model, coop::PandaModel>;
// Against the host: double reproduces it to rounding; float carries ~1e-7
// relative error. Against central differences (step h): O(h^2) truncation
// plus rounding / h.
constexpr double kTolerance =
    kHasReference ? (kIsDouble ? 1e-12 : 1e-5) : (kIsDouble ? 1e-6 : 2e-3);
constexpr double kStep = kIsDouble ? 1e-6 : 1e-2;  // [rad]

/// max |central difference of the object pose - J_obj column| at the ready pose.
double objectJacobianAgainstDifferences(const Sample& sample) {
  const coop::Transform<Scalar> ee_T_obj = coop::targets::grasp<Scalar, Model>(0);
  coop::KinematicsData<Scalar, Model> plus;
  coop::KinematicsData<Scalar, Model> minus;
  double worst = 0.0;
  for (int i = 0; i < Model::kDof; ++i) {
    coop::JointVector<Scalar, Model> qp = coop::targets::readyPose<Scalar, Model>();
    coop::JointVector<Scalar, Model> qm = qp;
    qp(i) += Scalar(kStep);
    qm(i) -= Scalar(kStep);
    coop::forwardKinematics(plus, qp);
    coop::forwardKinematics(minus, qm);
    const coop::Vec6<Scalar> fd =
        coop::poseError(coop::objectPose(plus, ee_T_obj), coop::objectPose(minus, ee_T_obj)) /
        Scalar(2 * kStep);
    for (int r = 0; r < 6; ++r) {
      const double d = std::fabs(double(fd(r)) - double(sample.J_obj(r, i)));
      if (!std::isfinite(d)) return HUGE_VAL;
      if (d > worst) worst = d;
    }
  }
  return worst;
}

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
  double diff = 0.0;
  if constexpr (kHasReference) {
    const auto& expected = coop::targets::reference::kKinematicsSample;
    static_assert(expected.size() == Sample::kValueCount, "reference header out of date");
    diff = coop::targets::maxAbsDifference(g_values, expected.data(), Sample::kValueCount);
  } else {
    diff = objectJacobianAgainstDifferences(g_sample);
  }

  console()
      .text("kinematics image, scalar = ")
      .text(kIsDouble ? "double" : "float")
      .text(", model = ")
      .text(Model::kName)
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
      .text(kHasReference ? "max |target - host| = " : "max |J_obj - central differences| = ")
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
