#pragma once
// A world for the SCIP emulator: sticks (circles in the scan plane, possibly
// moving), static walls, and the robots' bodies as capsules between their
// points of interest. Everything is given in world coordinates and projected
// onto the scan plane of the mount pose (a stick crossing the plane is a
// circle of its radius; a capsule's axis is projected, so keep bodies near the
// plane, as the paper's robots are).

#include <cstdint>
#include <string>
#include <vector>

#include "coop/laser/scan.hpp"

namespace coop::laser {

/// One robot's points of interest in the world, in chain order:
/// base, elbow, wrist, gripper, object (any chain of >= 2 points works).
struct RobotBody {
  std::vector<Vec3d> pois;
};

/// A stick (cylinder along the scan-plane normal). Static when period_s == 0,
/// else it moves sinusoidally between from and to: p(t) = from + (to - from) *
/// (1 - cos(2 pi (t + phase_s) / period_s)) / 2. It is present for
/// appear_s <= t < vanish_s (vanish_s < 0: forever).
struct Stick {
  Vec3d from = Vec3d::Zero();  ///< [m] world
  Vec3d to = Vec3d::Zero();    ///< [m] world
  double radius = 0.015;       ///< [m]
  double period_s = 0.0;
  double phase_s = 0.0;
  double appear_s = 0.0;
  double vanish_s = -1.0;

  bool presentAt(double t) const { return t >= appear_s && (vanish_s < 0.0 || t < vanish_s); }
  Vec3d positionAt(double t) const;
  Vec3d velocityAt(double t) const;
};

/// A static wall: the segment between two world points (projected on the plane).
struct Wall {
  Vec3d a = Vec3d::Zero();
  Vec3d b = Vec3d::Zero();
};

/// A scene at one instant, projected into the sensor's scan plane (sensor
/// frame x, y): circles and segments, ready for many rays.
struct PlaneGeometry {
  struct Circle {
    double x, y, r;
  };
  struct Segment {
    double ax, ay, bx, by;
  };
  std::vector<Circle> circles;
  std::vector<Segment> segments;

  /// Range [m] along the sensor-frame angle theta, +inf when nothing is hit.
  double cast(double theta) const;
};

struct Scene {
  ScanMount mount = ScanMount::paperDefault();
  std::vector<Stick> sticks;
  std::vector<Wall> walls;
  std::vector<RobotBody> robots;
  double robot_radius = 0.06;  ///< [m] capsule radius of the robots' bodies
  double noise_m = 0.0;        ///< standard deviation of range noise [m]
  std::uint32_t seed = 1;      ///< noise seed

  /// The paper's set-up: robot 1 at the origin, robot 2 at (0.956, 0, 0)
  /// facing it, both in the ready pose holding the object at z = 0.487
  /// between x = 0.307 and 0.649; a table (z = 0) and a back wall; one stick
  /// (r = 15 mm) that appears after 1 s and sweeps above the object along x
  /// between 0.15 and 0.80 m at z = 0.85 m with a 12 s period.
  static Scene paperDefault();

  /// The two robots' POI chains of paperDefault() (base, elbow, wrist, gripper, object).
  static std::vector<RobotBody> paperRobots();

  /// Parses a scene from JSON text (format in hub/laser/README.md); missing
  /// keys keep paperDefault() values except sticks/walls/robots, which a
  /// present key replaces. Throws LaserError on malformed input.
  static Scene fromJson(const std::string& text);
  static Scene fromFile(const std::string& path);

  /// The scene at time t in the scan plane.
  PlaneGeometry planeGeometry(double t) const;

  /// Range [m] from the sensor along the sensor-frame angle theta at time t,
  /// +inf when nothing is hit (no noise). For many rays use planeGeometry().
  double rayCast(double theta, double t) const { return planeGeometry(t).cast(theta); }
};

}  // namespace coop::laser
