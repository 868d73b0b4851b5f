#pragma once
// Reading and writing coop-plan scenarios (JSON, nlohmann-json). Host-only:
// errors are thrown as ScenarioError, whose message names the offending field.

#include <array>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "coop/planner.hpp"

namespace coop::tools {

/// The one exception type of the host tools' input handling.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed scenario: the team, the goal, the obstacles and the parameters.
struct Scenario {
  Params<double> params;
  Transform<double> w_T_goal;
  ObstacleSet<double> obstacles;
  std::array<RobotSetup<double>, kMaxRobots> robots{};
  std::array<JointVector<double>, kMaxRobots> q{};
  int robot_count = 0;
};

/// Parses and validates a scenario document; throws ScenarioError.
Scenario parseScenario(const nlohmann::json& doc);

/// {"p":[x,y,z],"q":[w,x,y,z]}, with all digits kept.
nlohmann::json poseToJson(const Transform<double>& T);
nlohmann::json jointsToJson(const JointVector<double>& q);

}  // namespace coop::tools
