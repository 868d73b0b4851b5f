#pragma once
// What a run measures at every physics step (the internal load, the stick's
// distance and contacts, the tube's deformation, the object's pose error)
// and the statistics of the summary.

#include <vector>

#include "coop/node/robot_node.hpp"
#include "experiment.hpp"
#include "internal_load.hpp"
#include "world.hpp"

namespace coop::sim {

struct StepSample {
  InternalLoad load;
  int contacts = 0;  ///< stick contacts now
  Vec3<double> stick = Vec3<double>::Zero();
  double min_stick_distance_m = 1e9;  ///< smallest POI to stick-axis distance
  double deformation_mm = 0.0;        ///< tube: largest node displacement in hand 1's frame
  Transform<double> w_T_obj;          ///< the object (stud: its body; tube: as the hands hold it)
  double pose_error_m = 0.0;          ///< to the transport reference
  double pose_error_rad = 0.0;
};

class RunMeter {
 public:
  /// Takes the tube's shape in hand 1's frame now as its undeformed shape.
  RunMeter(const World& world, const TeamLayout& layout);

  /// The measurements of the step just taken; they go into the statistics.
  const StepSample& measure(const World& world);
  void countCycle(node::CycleMode mode);
  void addPlanTime(double ms) { plan_ms_.push_back(ms); }
  void countHubRestart() { ++stats_.hub_restarts; }

  /// The statistics so far (duration and real-time factor as given).
  RunStats stats(const std::string& mode, double duration_s, double wall_s) const;

 private:
  std::vector<Vec3<double>> tubeInHand1(const World& world) const;

  const TeamLayout* layout_;
  std::vector<Vec3<double>> tube_ref_;
  StepSample sample_;
  RunStats stats_;
  double sum_t2_ = 0.0;
  double sum_m2_ = 0.0;
  long samples_ = 0;
  std::vector<double> plan_ms_;
  std::vector<Wrench> hands_;  ///< this step's grasp wrenches
};

}  // namespace coop::sim
