#pragma once
// Reading and writing coop-plan scenarios (JSON, nlohmann-json). Host-only:
// errors are thrown as ScenarioError, whose message names the offending field.

#include <array>
#include <stdexcept>
#include <string>
#include <tuple>

#include <nlohmann/json.hpp>

#include "arm_model.hpp"
#include "coop/planner.hpp"

namespace coop::tools {

/// The one exception type of the host tools' input handling.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A parsed scenario: the team, the goal, the obstacles and the parameters.
/// The "params" object holds for every robot; each model gets its own copy
/// (Params is typed on the model: its q_mpb defaults to that arm's pose).
struct Scenario {
  std::tuple<Params<double, PandaModel>, Params<double, Iiwa14Model>> model_params;
  Transform<double> w_T_goal;
  ObstacleSet<double> obstacles;
  std::array<RobotSetup<double>, kMaxRobots> robots{};
  std::array<JointVector<double>, kMaxRobots> q{};
  std::array<ArmModel, kMaxRobots> model{};
  /// robots[r].q_mpb when given (else the model's params.q_mpb).
  std::array<JointVector<double>, kMaxRobots> q_mpb{};
  std::array<bool, kMaxRobots> has_q_mpb{};
  int robot_count = 0;

  /// Robot r's parameters (its model's, with its own q_mpb if it has one).
  template <typename Model>
  Params<double, Model> paramsOf(int r) const {
    Params<double, Model> p = std::get<Params<double, Model>>(model_params);
    if (has_q_mpb[static_cast<std::size_t>(r)]) p.q_mpb = q_mpb[static_cast<std::size_t>(r)];
    return p;
  }
};

/// Parses and validates a scenario document; throws ScenarioError.
Scenario parseScenario(const nlohmann::json& doc);

/// {"p":[x,y,z],"q":[w,x,y,z]}, with all digits kept.
nlohmann::json poseToJson(const Transform<double>& T);
nlohmann::json jointsToJson(const JointVector<double>& q);

}  // namespace coop::tools
