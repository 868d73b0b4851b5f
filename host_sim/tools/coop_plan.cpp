// coop-plan: reads a scenario (JSON, from stdin or the file given as the only
// argument), runs LocalOptim for every robot, the agreement, and GroupOptim
// for every robot, and writes the result as JSON to stdout. Bad input: one
// line on stderr naming the field, exit code 2.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "coop/cli/cli.hpp"
#include "json_path_parser.hpp"
#include "scenario_json.hpp"

namespace {

using coop::tools::ScenarioError;
using nlohmann::json;

json readInput(const std::string& path) {
  try {
    if (!path.empty()) {
      std::ifstream in(path);
      if (!in) throw ScenarioError(path + ": cannot open the file");
      return coop::tools::parseJsonWithPaths(in);
    }
    return coop::tools::parseJsonWithPaths(std::cin);
  } catch (const json::exception& e) {
    throw ScenarioError(std::string("malformed JSON: ") + e.what());
  }
}

template <typename Model>
bool insideLimits(const coop::JointVector<double, Model>& q) {
  for (int i = 0; i < q.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(q(i) >= Model::kQMin[k] && q(i) <= Model::kQMax[k])) return false;
  }
  return true;
}

json costsToJson(const coop::PlanCosts<double>& c) {
  return {{"trp", c.trp}, {"obs", c.obs}, {"mpb", c.mpb}, {"lim", c.lim}};
}

std::string robotField(int r) { return "robots[" + std::to_string(r) + "]"; }

/// One robot's two planner calls, in its own model's types: LocalOptim when
/// built, GroupOptim once the team has agreed on the object pose.
template <typename Model>
class RobotPlan {
 public:
  RobotPlan(const coop::tools::Scenario& s, int r) : s_(s), r_(r), params_(s.paramsOf<Model>(r)) {}

  coop::Transform<double> proposeObjectPose() {
    const auto k = static_cast<std::size_t>(r_);
    const coop::Status st =
        coop::localOptim(s_.robots[k], params_, ws_, s_.q[k], s_.w_T_goal, s_.obstacles, local_);
    if (st != coop::Status::kOk) {
      throw ScenarioError(robotField(r_) + ": LocalOptim rejected the input (" +
                          coop::toString(st) + ")");
    }
    return local_.w_T_obj_d0;
  }

  json followAgreement(const coop::Transform<double>& agreed) {
    const auto k = static_cast<std::size_t>(r_);
    const coop::Status st =
        coop::groupOptim(s_.robots[k], params_, ws_, s_.q[k], agreed, s_.obstacles, group_);
    if (st != coop::Status::kOk) {
      throw ScenarioError(robotField(r_) + ": GroupOptim rejected the input (" +
                          coop::toString(st) + ")");
    }
    json robot;
    robot["model"] = Model::kName;
    robot["q_d0"] = coop::tools::jointsToJson(local_.q_d0);
    robot["T_obj_d0"] = coop::tools::poseToJson(local_.w_T_obj_d0);
    robot["q_d"] = coop::tools::jointsToJson(group_.q_d);
    robot["T_obj"] = coop::tools::poseToJson(group_.w_T_obj);
    robot["local_cost"] = costsToJson(local_.cost);
    robot["group_cost"] = costsToJson(group_.cost);
    robot["convergence"] = {
        {"local_qdot", local_.convergence.last_qdot},
        {"group_qdot", group_.convergence.last_qdot},
        {"switches", local_.convergence.switches + group_.convergence.switches}};
    robot["limits_ok"] = insideLimits<Model>(local_.q_d0) && insideLimits<Model>(group_.q_d);
    robot["limit_active"] = local_.limit_active || group_.limit_active;
    robot["damped"] = group_.damped;
    robot["status"] = coop::toString(st);
    return robot;
  }

 private:
  const coop::tools::Scenario& s_;
  int r_;
  coop::Params<double, Model> params_;
  coop::PlannerWorkspace<double, Model> ws_;
  coop::LocalResult<double, Model> local_;
  coop::GroupResult<double, Model> group_;
};

/// A robot's plan behind one type, whatever its model.
class AnyRobotPlan {
 public:
  AnyRobotPlan(const coop::tools::Scenario& s, int r) : plan_(make(s, r)) {}
  coop::Transform<double> proposeObjectPose() {
    return std::visit([](auto& p) { return p.proposeObjectPose(); }, plan_);
  }
  json followAgreement(const coop::Transform<double>& agreed) {
    return std::visit([&](auto& p) { return p.followAgreement(agreed); }, plan_);
  }

 private:
  using Plans = std::variant<RobotPlan<coop::PandaModel>, RobotPlan<coop::Iiwa14Model>>;

  static Plans make(const coop::tools::Scenario& s, int r) {
    return coop::tools::withArmModel(s.model[static_cast<std::size_t>(r)], [&](auto model) {
      return Plans(std::in_place_type<RobotPlan<decltype(model)>>, s, r);
    });
  }

  Plans plan_;
};

json run(const coop::tools::Scenario& s) {
  using namespace coop;
  std::vector<std::unique_ptr<AnyRobotPlan>> plans;
  PoseSet<double, kMaxRobots> proposals;
  for (int r = 0; r < s.robot_count; ++r) {
    plans.push_back(std::make_unique<AnyRobotPlan>(s, r));
    (void)proposals.push(plans.back()->proposeObjectPose());
  }
  Transform<double> agreed;
  const Status agreement = agreeOnObjectPose(proposals, agreed);
  if (agreement != Status::kOk) {
    throw ScenarioError(std::string("robots: the proposals have no mean (") + toString(agreement) +
                        ")");
  }
  json out;
  out["T_obj_d"] = tools::poseToJson(agreed);
  out["robots"] = json::array();
  for (auto& plan : plans) out["robots"].push_back(plan->followAgreement(agreed));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  coop::cli::App app("coop-plan",
                     "Reads a scenario (JSON; stdin when no file is given), runs LocalOptim,\n"
                     "the agreement and GroupOptim for every robot, and writes\n"
                     "{\"T_obj_d\": pose, \"robots\": [...]} to stdout (README, \"coop-plan\").");
  std::string path;
  app.positional("SCENARIO", path, "the scenario file, e.g. host_sim/scenarios/paper_two_arms.json")
      .file();
  if (const auto rc = app.parse(argc, argv)) return *rc;
  try {
    const json result = run(coop::tools::parseScenario(readInput(path)));
    std::cout << result.dump(2) << '\n';
    return 0;
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "coop-plan: %s\n", e.what());
    return 2;
  }
}
