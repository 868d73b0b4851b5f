#pragma once
// A virtual Hokuyo UTM-30LX in the MuJoCo world: one mj_ray per step
// (AMIN..AMAX: 1081 beams over 270 degrees) in the scan plane of its mount.
// Live mode publishes the ranges to the SCIP 2.0 emulator (hub/laser), which
// the real hub reads over TCP; lockstep mode turns them into the Scan a SCIP
// client would decode (millimetres, error code outside [DMIN, DMAX]) and hands
// it to the hub's LaserFeed in memory.

#include <vector>

#include "coop/laser/scan.hpp"
#include "coop/laser/scip_decoder.hpp"
#include "world.hpp"

namespace coop::sim {

class VirtualHokuyo {
 public:
  explicit VirtualHokuyo(const laser::ScanMount& mount,
                         const laser::SensorParams& params = laser::SensorParams::utm30lx());

  /// The range [m] seen at each step 0..AMAX (+inf: nothing hit, or a step
  /// outside AMIN..AMAX).
  std::vector<double> rangesByStep(const World& world) const;

  /// The decoded scan of these ranges (steps AMIN..AMAX, cluster 1) at time_s.
  laser::Scan toScan(const std::vector<double>& ranges_by_step, double time_s) const;

  const laser::ScanMount& mount() const { return mount_; }
  const laser::SensorParams& params() const { return params_; }

 private:
  laser::ScanMount mount_;
  laser::SensorParams params_;
  std::vector<Vec3<double>> directions_;  ///< world unit direction per step
};

}  // namespace coop::sim
