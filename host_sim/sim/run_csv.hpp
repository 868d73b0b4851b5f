#pragma once
// The run's time series: <mode>.csv, one row per planner cycle (identical
// between lockstep reruns), and <mode>_timing.csv, each robot's planner time
// per cycle (wall clock, so never identical). Columns: host_sim/sim/README.md.

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "run_meter.hpp"
#include "world.hpp"

namespace coop::sim {

/// One robot's part of a row.
struct RobotRow {
  std::uint32_t round = 0;  ///< the agreement round its cycle used
  const char* mode = "";    ///< the cycle's mode (agreed, late, holding, waiting)
  double cost_trp = 0.0, cost_obs = 0.0, cost_mpb = 0.0;  ///< of the plan it followed
  double plan_ms = 0.0;                                   ///< its planner time (the timing file)
};

class RunCsv {
 public:
  /// Opens both files in dir; throws SimError when it cannot.
  RunCsv(const std::string& dir, const std::string& mode, int robots);
  const std::string& path() const { return path_; }

  void row(double t, const StepSample& s, const World& world, const std::vector<RobotRow>& robots);
  /// Flushes; throws SimError if anything was not written.
  void close();

 private:
  std::string path_;
  std::ofstream csv_;
  std::ofstream timing_;
};

}  // namespace coop::sim
