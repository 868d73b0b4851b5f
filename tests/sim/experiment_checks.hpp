#pragma once
// What the lockstep experiment tests check, shared by the short-routine suite
// (test_sim_experiment.cpp) and the paper-routine one
// (test_sim_paper_routine.cpp).

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "summary.hpp"

namespace coop::sim::test {

namespace fs = std::filesystem;

inline std::string freshDir(const std::string& name) {
  const fs::path dir =
      fs::path(testing::TempDir()) / ("coop-sim-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

/// One lockstep run of `routine` (a routine file).
inline RunResult runRoutine(const std::string& routine, ObjectKind object, bool coordinated,
                            const std::string& dir, bool use_float = false,
                            const std::vector<ArmModel>& team = {ArmModel::kPanda,
                                                                 ArmModel::kPanda}) {
  ExperimentOptions o;
  o.team = team;
  o.object = object;
  o.coordinated = coordinated;
  o.use_float = use_float;
  o.work_dir = dir;
  return runExperiment(Routine::fromFile(routine), o);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void print(const RunStats& s) {
  std::printf(
      "%-14s peak t %.2f N, peak m %.3f Nm, deform %.2f mm, stick %.3f m, contacts %d, "
      "pose end %.3f mm, cycles agreed %d late %d holding %d waiting %d\n",
      s.mode.c_str(), s.peak_tension_n, s.peak_moment_nm, s.peak_deformation_mm,
      s.min_stick_distance_m, s.contact_steps, s.final_pose_error_mm, s.cycles_agreed,
      s.cycles_late, s.cycles_holding, s.cycles_waiting);
}

/// Both modes of `routine` with the stud: coordinated peaks at most a tenth of
/// the uncoordinated ones, no contact, the stick came near, mostly agreed
/// cycles, the object back at its reference, joint speeds within the limits.
inline void expectCoordinationKeepsTheStudsLoadUnderATenth(const std::string& routine,
                                                           const std::vector<ArmModel>& team,
                                                           const std::string& name) {
  const std::string dir = freshDir(name);
  const auto t0 = std::chrono::steady_clock::now();
  const RunStats off = runRoutine(routine, ObjectKind::kStud, false, dir, false, team).stats;
  const RunStats on = runRoutine(routine, ObjectKind::kStud, true, dir, false, team).stats;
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

}  // namespace coop::sim::test
