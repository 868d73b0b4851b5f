#pragma once
// One run of the paper's experiment in physics: a team in the MuJoCo world,
// every robot's firmware node planning at the planner period, the hub either
// in memory on simulated time (lockstep: bit-identical reruns) or the real
// coop-hub process over UDP on loopback in real time (live), the virtual
// Hokuyo feeding the hub's laser path, the stick moved by a routine, and the
// internal load measured at every physics step.

#include <functional>
#include <string>
#include <vector>

#include "routine.hpp"
#include "team_model.hpp"

namespace coop::sim {

struct ExperimentOptions {
  /// The robots' arms, robot 1 first (teamLayout places them); the paper's two Pandas by default.
  std::vector<ArmModel> team{ArmModel::kPanda, ArmModel::kPanda};
  ObjectKind object = ObjectKind::kStud;
  bool coordinated = true;
  bool live = false;
  bool use_float =
      false;  ///< every robot's firmware (planner, interpolator, PD) in float (Pandas only)
  double period_s = 0.01;  ///< planner cycle [s] (a multiple of the 1 ms physics step)
  double latency_s =
      0.003;  ///< lockstep: a cycle's reference takes effect this long after it starts
  /// Every robot reaches each new reference in this time (the timed segments
  /// of ReferenceInterpolator, the same for the whole team: see sim_robot.hpp).
  double smoothing_s = 0.1;
  std::string work_dir;     ///< where the model, logs (and in live mode the key and hub config) go
  std::string hub_program;  ///< live: the coop-hub executable
  double kill_hub_at_s = -1;  ///< live: SIGKILL the hub at this time (< 0: never) ...
  double hub_down_s = 1.0;    ///<   and start it again this long after
  std::function<void(const std::string&)> progress;  ///< a line now and then (may be empty)
};

/// What a run measured (the summary), besides its CSV.
struct RunStats {
  std::string mode;  ///< "coordinated" or "uncoordinated"
  double duration_s = 0.0;
  double peak_tension_n = 0.0;  ///< max |t| over every physics step after the settling
  double rms_tension_n = 0.0;
  double peak_moment_nm = 0.0;  ///< max |m_int|
  double rms_moment_nm = 0.0;
  double peak_deformation_mm = 0.0;   ///< tube: largest node displacement in hand 1's frame
  double min_stick_distance_m = 1e9;  ///< smallest POI to stick-axis distance
  int contact_steps = 0;              ///< physics steps with a stick contact
  double final_pose_error_mm = 0.0;   ///< object vs its transport reference, at the end
  double max_pose_error_mm = 0.0;
  double plan_ms_median = 0.0;  ///< planner time of one robot's cycle (LocalOptim + GroupOptim)
  double plan_ms_max = 0.0;
  double real_time_factor = 0.0;  ///< simulated seconds per wall-clock second
  int cycles_agreed = 0, cycles_late = 0, cycles_holding = 0, cycles_waiting = 0;
  int hub_restarts = 0;
  double max_joint_speed_ratio = 0.0;  ///< max |qdot_i| / qdot_max_i of any arm
};

struct RunResult {
  RunStats stats;
  std::string csv_path;
  /// Per cycle: every robot's joint angles and the tension (for the float/double comparison).
  std::vector<std::vector<double>> trajectory;
};

/// Runs one mode of the routine; the CSV goes to options.work_dir/<mode>.csv.
/// Throws SimError on bad options or a model or process that fails.
RunResult runExperiment(const Routine& routine, const ExperimentOptions& options);

}  // namespace coop::sim
