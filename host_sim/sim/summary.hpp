#pragma once
// The run folder's summary.json and the table coop-sim prints at the end.

#include <string>
#include <vector>

#include "coop/kinematics/transform.hpp"
#include "experiment.hpp"

namespace coop::sim {

struct RunInfo {
  std::string routine;  ///< its name (or file)
  std::string team;     ///< the robots' models, robot 1 first ("panda,iiwa14")
  std::string object;   ///< stud or tube
  std::string hub;      ///< lockstep or live
  std::string scalar;   ///< double or float
  double period_ms = 10.0;
  std::vector<Vec3<double>> bases;  ///< every robot's base in the world (for the stick figures)
};

/// The float-vs-double comparison of --scalar float.
struct ScalarComparison {
  bool present = false;
  double max_joint_difference_rad = 0.0;
  double max_tension_difference_n = 0.0;
};

/// JSON text of the summary: the info, each run's stats, the coordinated /
/// uncoordinated ratios when both ran.
std::string summaryJson(const RunInfo& info, const std::vector<RunStats>& runs,
                        const ScalarComparison& scalar);

/// The human-readable table of the same figures.
std::string summaryTable(const RunInfo& info, const std::vector<RunStats>& runs,
                         const ScalarComparison& scalar);

/// Largest differences between two runs' trajectories (joint angles, tension).
ScalarComparison compareTrajectories(const std::vector<std::vector<double>>& a,
                                     const std::vector<std::vector<double>>& b);

}  // namespace coop::sim
