#pragma once
// A stick routine: where the kinematic stick is over time. JSON, strict
// (an unknown key is an error naming it and its path; "name" and
// "description" are free text):
//
//   {"name": "paper", "description": "...",
//    "duration_s": 60,
//    "stick": {"radius": 0.02,
//              "keyframes": [{"t": 0, "x": 0.478, "z": 1.6},
//                            {"t": 4, "x": 0.15, "z": 0.8, "y": 0.0}, ...]}}
//
// Between keyframes the stick moves along a straight line with a smoothstep
// time profile (at rest at every keyframe; two equal keyframes hold it);
// before the first and after the last it stays there. x, z: where its axis
// crosses the XZ plane [m]; y (default 0): the offset of its centre along its
// axis, so it can be brought in from the side.

#include <string>
#include <vector>

#include "coop/kinematics/transform.hpp"

namespace coop::sim {

struct Keyframe {
  double t = 0.0;                          ///< [s]
  Vec3<double> at = Vec3<double>::Zero();  ///< stick centre [m]
};

struct Routine {
  std::string name;
  std::string description;
  double duration_s = 0.0;
  double stick_radius = 0.02;
  std::vector<Keyframe> keyframes;

  /// The stick centre at time t.
  Vec3<double> stickAt(double t) const;

  /// Parses and checks a routine; throws SimError naming the file position
  /// (JSON path, as "stick.keyframes[2].x") of the problem.
  static Routine fromJson(const std::string& text, const std::string& origin);
  static Routine fromFile(const std::string& path);
};

}  // namespace coop::sim
