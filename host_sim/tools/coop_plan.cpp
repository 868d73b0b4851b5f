// coop-plan: reads a scenario (JSON, from stdin or the file given as the only
// argument), runs LocalOptim for every robot, the agreement, and GroupOptim
// for every robot, and writes the result as JSON to stdout. Bad input: one
// line on stderr naming the field, exit code 2.

#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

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

bool insideLimits(const coop::JointVector<double>& q) {
  for (int i = 0; i < q.size(); ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(q(i) >= coop::PandaModel::kQMin[k] && q(i) <= coop::PandaModel::kQMax[k])) return false;
  }
  return true;
}

json costsToJson(const coop::PlanCosts<double>& c) {
  return {{"trp", c.trp}, {"obs", c.obs}, {"mpb", c.mpb}, {"lim", c.lim}};
}

json run(const coop::tools::Scenario& s) {
  using namespace coop;
  PlannerWorkspace<double> ws;
  std::array<LocalResult<double>, kMaxRobots> local{};
  std::array<GroupResult<double>, kMaxRobots> group{};
  PoseSet<double, kMaxRobots> proposals;
  const auto robotField = [](int r) { return "robots[" + std::to_string(r) + "]"; };
  for (int r = 0; r < s.robot_count; ++r) {
    const auto k = static_cast<std::size_t>(r);
    const Status st =
        localOptim(s.robots[k], s.params, ws, s.q[k], s.w_T_goal, s.obstacles, local[k]);
    if (st != Status::kOk)
      throw ScenarioError(robotField(r) + ": LocalOptim rejected the input (" + toString(st) + ")");
    (void)proposals.push(local[k].w_T_obj_d0);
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
  for (int r = 0; r < s.robot_count; ++r) {
    const auto k = static_cast<std::size_t>(r);
    const Status st = groupOptim(s.robots[k], s.params, ws, s.q[k], agreed, s.obstacles, group[k]);
    if (st != Status::kOk)
      throw ScenarioError(robotField(r) + ": GroupOptim rejected the input (" + toString(st) + ")");
    json robot;
    robot["q_d0"] = tools::jointsToJson(local[k].q_d0);
    robot["T_obj_d0"] = tools::poseToJson(local[k].w_T_obj_d0);
    robot["q_d"] = tools::jointsToJson(group[k].q_d);
    robot["T_obj"] = tools::poseToJson(group[k].w_T_obj);
    robot["local_cost"] = costsToJson(local[k].cost);
    robot["group_cost"] = costsToJson(group[k].cost);
    robot["convergence"] = {
        {"local_qdot", local[k].convergence.last_qdot},
        {"group_qdot", group[k].convergence.last_qdot},
        {"switches", local[k].convergence.switches + group[k].convergence.switches}};
    robot["limits_ok"] = insideLimits(local[k].q_d0) && insideLimits(group[k].q_d);
    robot["limit_active"] = local[k].limit_active || group[k].limit_active;
    robot["damped"] = group[k].damped;
    robot["status"] = toString(st);
    out["robots"].push_back(robot);
  }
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
