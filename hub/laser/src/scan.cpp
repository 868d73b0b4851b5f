#include "coop/laser/scan.hpp"

namespace coop::laser {

Scan Scan::fromRaw(const RawScan& raw, const SensorParams& params, double host_time_s) {
  Scan s;
  s.host_time_s = host_time_s;
  s.sensor_time_ms = raw.timestamp_ms;
  s.first_step = raw.start_step;
  s.cluster = raw.cluster;
  s.ares = params.ares;
  s.afrt = params.afrt;
  s.ranges_m.resize(raw.values.size());
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < raw.values.size(); ++i) {
    const std::uint32_t v = raw.values[i];
    s.ranges_m[i] = (v >= params.dmin && v <= params.dmax) ? static_cast<float>(v) * 1e-3f : nan;
  }
  return s;
}

ScanMount ScanMount::fromAxes(const Vec3d& origin, const Vec3d& forward, const Vec3d& normal) {
  const Vec3d z = normal.normalized();
  Vec3d x = forward - forward.dot(z) * z;
  x.normalize();
  const Vec3d y = z.cross(x);
  ScanMount m;
  m.w_T_s.R.col(0) = x;
  m.w_T_s.R.col(1) = y;
  m.w_T_s.R.col(2) = z;
  m.w_T_s.p = origin;
  return m;
}

ScanMount ScanMount::paperDefault() {
  return fromAxes(Vec3d(0.478, 0.0, 1.2), Vec3d(0.0, 0.0, -1.0), Vec3d(0.0, 1.0, 0.0));
}

}  // namespace coop::laser
