#pragma once
// A scan in metric units, and the scanner's mount pose in the world.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "coop/kinematics/transform.hpp"
#include "coop/laser/scip_decoder.hpp"

namespace coop::laser {

using Vec3d = Vec3<double>;

/// One scan: ranges per beam, beam i at step first_step + i * cluster.
/// The sensor frame s: x = the front direction (step AFRT), z = the rotation
/// axis, angles counter-clockwise about z (SCIP: step numbers increase
/// counter-clockwise seen from above); the beams lie in the s-frame XY plane.
struct Scan {
  double host_time_s = 0.0;          ///< steady-clock time the scan was decoded [s]
  std::uint32_t sensor_time_ms = 0;  ///< sensor time stamp [ms], 24-bit wrap
  int first_step = 0;                ///< step of beam 0
  int cluster = 1;                   ///< steps per beam
  int ares = 1440;                   ///< steps per turn (PP ARES)
  int afrt = 540;                    ///< front step (PP AFRT)
  std::vector<float> ranges_m;       ///< [m]; NaN = no point (error code or out of [DMIN, DMAX])

  /// Angle of beam i in the sensor frame [rad] (the centre of its step group).
  double angle(std::size_t i) const {
    const double step = first_step + static_cast<double>(i) * cluster + 0.5 * (cluster - 1);
    return (step - afrt) * (2.0 * kPiD / ares);
  }
  std::size_t size() const { return ranges_m.size(); }

  /// Converts a decoded frame: values outside [DMIN, DMAX] (the sensor's error
  /// codes lie below DMIN) become NaN.
  static Scan fromRaw(const RawScan& raw, const SensorParams& params, double host_time_s);

  static constexpr double kPiD = 3.14159265358979323846;
};

/// The scanner's pose in the world: w_T_s.
struct ScanMount {
  Transform<double> w_T_s;

  /// Builds the pose from the sensor origin in the world, its front direction
  /// (the beam at step AFRT) and the scan-plane normal (the rotation axis,
  /// angles counter-clockwise about it). forward is made orthogonal to normal.
  static ScanMount fromAxes(const Vec3d& origin, const Vec3d& forward, const Vec3d& normal);

  /// The paper's set-up: laser plane = world XZ plane, scanner above the
  /// object at (0.478, 0, 1.2) looking down (-Z), normal +Y.
  static ScanMount paperDefault();

  Vec3d normal() const { return w_T_s.R.col(2); }
  /// World point of a beam of range r [m] at sensor angle theta [rad].
  Vec3d beamPoint(double r, double theta) const {
    return w_T_s.act(Vec3d(r * std::cos(theta), r * std::sin(theta), 0.0));
  }
};

}  // namespace coop::laser
