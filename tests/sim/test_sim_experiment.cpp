// The experiment in lockstep on the short routine (the stick held near robot
// 1's wrist, then taken away): what coordination does to the object.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "experiment.hpp"
#include "summary.hpp"

namespace coop::sim {
namespace {

namespace fs = std::filesystem;

std::string freshDir(const std::string& name) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("coop-sim-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

RunResult runShort(ObjectKind object, bool coordinated, const std::string& dir,
                   bool use_float = false,
                   const std::vector<ArmModel>& team = {ArmModel::kPanda, ArmModel::kPanda}) {
  ExperimentOptions o;
  o.team = team;
  o.object = object;
  o.coordinated = coordinated;
  o.use_float = use_float;
  o.work_dir = dir;
  return runExperiment(Routine::fromFile(COOP_SIM_TEST_ROUTINE), o);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void print(const RunStats& s) {
  std::printf(
      "%-14s peak t %.2f N, peak m %.3f Nm, deform %.2f mm, stick %.3f m, contacts %d, "
      "pose end %.3f mm, cycles agreed %d late %d holding %d waiting %d\n",
      s.mode.c_str(), s.peak_tension_n, s.peak_moment_nm, s.peak_deformation_mm,
      s.min_stick_distance_m, s.contact_steps, s.final_pose_error_mm, s.cycles_agreed,
      s.cycles_late, s.cycles_holding, s.cycles_waiting);
}

void expectCoordinationKeepsTheStudsLoadUnderATenth(const std::vector<ArmModel>& team,
                                                    const std::string& name) {
  const std::string dir = freshDir(name);
  const auto t0 = std::chrono::steady_clock::now();
  const RunStats off = runShort(ObjectKind::kStud, false, dir, false, team).stats;
  const RunStats on = runShort(ObjectKind::kStud, true, dir, false, team).stats;
  std::printf("team %s (%.1f s for both runs)\n", teamName(team).c_str(),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  print(off);
  print(on);
  // The uncoordinated arms pull the stud apart (or squeeze it) while one avoids the stick.
  EXPECT_GT(off.peak_tension_n, 10.0);
  EXPECT_LE(on.peak_tension_n, 0.1 * off.peak_tension_n);
  EXPECT_LE(on.peak_moment_nm, 0.1 * off.peak_moment_nm);
  EXPECT_EQ(on.contact_steps, 0);
  // The robots did react to the stick (it came within the reaction radius)...
  EXPECT_LT(on.min_stick_distance_m, 0.3);
  // ... and the team was coordinated most of the time.
  EXPECT_GT(on.cycles_agreed,
            0.8 * (on.cycles_agreed + on.cycles_late + on.cycles_holding + on.cycles_waiting));
  // After the stick has left, the object is back at its transport reference.
  EXPECT_LT(on.final_pose_error_mm, 1.0);
  EXPECT_LE(on.max_joint_speed_ratio, 1.0);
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
