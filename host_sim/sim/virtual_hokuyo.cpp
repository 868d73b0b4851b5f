#include "virtual_hokuyo.hpp"

#include <cmath>
#include <limits>

namespace coop::sim {

VirtualHokuyo::VirtualHokuyo(const laser::ScanMount& mount, const laser::SensorParams& params)
    : mount_(mount), params_(params) {
  directions_.resize(static_cast<std::size_t>(params_.amax) + 1, Vec3<double>::Zero());
  for (int step = params_.amin; step <= params_.amax; ++step) {
    const double theta = (step - params_.afrt) * (2.0 * laser::Scan::kPiD / params_.ares);
    directions_[static_cast<std::size_t>(step)] = mount_.beamPoint(1.0, theta) - mount_.w_T_s.p;
  }
}

std::vector<double> VirtualHokuyo::rangesByStep(const World& world) const {
  std::vector<double> out(directions_.size(), std::numeric_limits<double>::infinity());
  for (int step = params_.amin; step <= params_.amax; ++step) {
    const auto i = static_cast<std::size_t>(step);
    out[i] = world.castRay(mount_.w_T_s.p, directions_[i]);
  }
  return out;
}

laser::Scan VirtualHokuyo::toScan(const std::vector<double>& ranges_by_step, double time_s) const {
  laser::RawScan raw;
  raw.command = "MD";
  raw.start_step = params_.amin;
  raw.end_step = params_.amax;
  raw.cluster = 1;
  raw.remaining = 0;
  raw.timestamp_ms = static_cast<std::uint32_t>(time_s * 1000.0) & 0xFFFFFFu;
  for (int step = params_.amin; step <= params_.amax; ++step) {
    const double r = ranges_by_step[static_cast<std::size_t>(step)];
    const double mm = std::isfinite(r) ? std::round(r * 1000.0) : 0.0;
    // As the sensor (and the emulator): error code 1 where nothing valid is seen.
    raw.values.push_back(mm >= params_.dmin && mm <= params_.dmax ? static_cast<std::uint32_t>(mm)
                                                                  : 1u);
  }
  return laser::Scan::fromRaw(raw, params_, time_s);
}

}  // namespace coop::sim
