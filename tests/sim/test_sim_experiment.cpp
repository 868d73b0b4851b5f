// The experiment in lockstep on the short routine (the stick held near robot
// 1's wrist, then taken away): what coordination does to the object.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiment_checks.hpp"

namespace coop::sim {
namespace {

using test::freshDir;
using test::print;
using test::slurp;

RunResult runShort(ObjectKind object, bool coordinated, const std::string& dir,
                   bool use_float = false) {
  return test::runRoutine(COOP_SIM_TEST_ROUTINE, object, coordinated, dir, use_float);
}

void expectCoordinationKeepsTheStudsLoadUnderATenth(const std::vector<ArmModel>& team,
                                                    const std::string& name) {
  test::expectCoordinationKeepsTheStudsLoadUnderATenth(COOP_SIM_TEST_ROUTINE, team, name);
}

TEST(SimExperiment, CoordinationKeepsTheStudsInternalLoadUnderATenthWithoutContact) {
  expectCoordinationKeepsTheStudsLoadUnderATenth({ArmModel::kPanda, ArmModel::kPanda}, "stud");
}

TEST(SimExperiment, MixedTeamPandaAndIiwaKeepsTheStudsLoadUnderATenthWithoutContact) {
  expectCoordinationKeepsTheStudsLoadUnderATenth({ArmModel::kPanda, ArmModel::kIiwa14}, "mixed2");
}

TEST(SimExperiment, MixedTeamOfTwoPandasAndAnIiwaKeepsTheLoadUnderATenthWithoutContact) {
  expectCoordinationKeepsTheStudsLoadUnderATenth(
      {ArmModel::kPanda, ArmModel::kPanda, ArmModel::kIiwa14}, "mixed3");
}

TEST(SimExperiment, CoordinationKeepsTheTubesDeformationUnderATenth) {
  const std::string dir = freshDir("tube");
  const RunStats off = runShort(ObjectKind::kTube, false, dir).stats;
  const RunStats on = runShort(ObjectKind::kTube, true, dir).stats;
  print(off);
  print(on);
  EXPECT_GT(off.peak_deformation_mm, 5.0);  // visibly deformed
  EXPECT_LE(on.peak_deformation_mm, 0.1 * off.peak_deformation_mm);
  EXPECT_EQ(on.contact_steps, 0);
}

TEST(SimExperiment, TwoLockstepRunsWriteIdenticalCsvs) {
  const std::string a = freshDir("rerun-a");
  const std::string b = freshDir("rerun-b");
  const RunResult ra = runShort(ObjectKind::kStud, true, a);
  const RunResult rb = runShort(ObjectKind::kStud, true, b);
  const std::string ca = slurp(ra.csv_path);
  ASSERT_GT(ca.size(), 10000u);
  EXPECT_TRUE(ca == slurp(rb.csv_path)) << "the lockstep CSVs differ";
}

TEST(SimExperiment, FloatFirmwareStaysCloseToDouble) {
  const std::string dir = freshDir("float");
  const RunResult f = runShort(ObjectKind::kStud, true, dir, true);
  const RunResult d = runShort(ObjectKind::kStud, true, freshDir("double"));
  const ScalarComparison c = compareTrajectories(f.trajectory, d.trajectory);
  std::printf("float vs double: %.3e rad, %.4f N\n", c.max_joint_difference_rad,
              c.max_tension_difference_n);
  EXPECT_LT(c.max_joint_difference_rad, 1e-3);
  EXPECT_LT(c.max_tension_difference_n, 1.0);
  EXPECT_LE(f.stats.peak_tension_n, 0.1 * 10.0 + d.stats.peak_tension_n);
}

}  // namespace
}  // namespace coop::sim
