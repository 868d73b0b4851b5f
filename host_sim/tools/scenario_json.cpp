#include "scenario_json.hpp"

#include <cmath>
#include <cstdint>

#include "coop/cli/strict_json.hpp"

namespace coop::tools {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw ScenarioError(field + ": " + what);
}

double number(const json& v, const std::string& field) {
  if (!v.is_number()) fail(field, "expected a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(field, "not a finite number");
  return x;
}

template <int N>
Eigen::Matrix<double, N, 1> vector(const json& v, const std::string& field) {
  if (!v.is_array()) fail(field, "expected a list of " + std::to_string(N) + " numbers");
  if (v.size() != static_cast<std::size_t>(N)) {
    fail(field, "expected " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
  }
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    out(i) = number(v[static_cast<std::size_t>(i)], field + "[" + std::to_string(i) + "]");
  }
  return out;
}

/// A number (times identity), a list (the diagonal) or a list of N rows.
template <int N>
Eigen::Matrix<double, N, N> matrix(const json& v, const std::string& field) {
  if (v.is_number()) return number(v, field) * Eigen::Matrix<double, N, N>::Identity();
  if (!v.is_array()) fail(field, "expected a number, a list (diagonal) or a list of rows");
  if (v.size() != static_cast<std::size_t>(N)) {
    fail(field, "expected " + std::to_string(N) + " entries, got " + std::to_string(v.size()));
  }
  Eigen::Matrix<double, N, N> out = Eigen::Matrix<double, N, N>::Zero();
  if (v[0].is_array()) {
    for (int r = 0; r < N; ++r) {
      out.row(r) = vector<N>(v[static_cast<std::size_t>(r)], field + "[" + std::to_string(r) + "]")
                       .transpose();
    }
  } else {
    out.diagonal() = vector<N>(v, field);
  }
  return out;
}

/// Throws naming the first key of obj (at path) that is not in known.
void rejectUnknownKeys(const json& obj, const std::string& path,
                       std::initializer_list<const char*> known) {
  const std::string key = cli::unknownKey(obj, path, known);
  if (!key.empty()) fail(key, "unknown key (a typo? README, \"coop-plan\", lists the keys)");
}

Transform<double> pose(const json& v, const std::string& field) {
  if (!v.is_object()) fail(field, "expected a pose {\"p\":[x,y,z],\"q\":[w,x,y,z]}");
  rejectUnknownKeys(v, field, {"p", "q"});
  if (!v.contains("p")) fail(field + ".p", "missing");
  if (!v.contains("q")) fail(field + ".q", "missing");
  Transform<double> T;
  T.p = vector<3>(v["p"], field + ".p");
  const Eigen::Vector4d q = vector<4>(v["q"], field + ".q");
  const double n = q.norm();
  if (std::abs(n - 1.0) > 1e-3) {
    fail(field + ".q", "not a unit quaternion (norm " + std::to_string(n) + ")");
  }
  T.R = rotationFromQuaternion(Quat<double>(q(0), q(1), q(2), q(3)));
  return T;
}

const json& required(const json& obj, const char* key, const std::string& field) {
  if (!obj.is_object() || !obj.contains(key))
    fail(field.empty() ? key : field + "." + key, "missing");
  return obj[key];
}

/// The parameter set a scenario's params start from: `"preset"` at the top
/// level or in "params", "default" (Params{}: the smooth law and the fast
/// solver) or "paper" (paperParams(): the paper's switched law and its
/// 500-step Euler loop); "default" when absent. The other params keys override it.
enum class Preset : std::uint8_t { kDefault, kPaper };

Preset parsePreset(const json& doc, const json& params) {
  const json* preset = doc.contains("preset") ? &doc["preset"] : nullptr;
  std::string field = "preset";
  if (params.is_object() && params.contains("preset")) {
    if (preset != nullptr && *preset != params["preset"]) {
      fail("params.preset", "differs from the top-level \"preset\" (give it once)");
    }
    preset = &params["preset"];
    field = "params.preset";
  }
  if (preset == nullptr || *preset == "default") return Preset::kDefault;
  if (*preset == "paper") return Preset::kPaper;
  fail(field, "expected \"default\" or \"paper\"");
}

template <typename Model>
void parseParams(const json& p, Preset preset, Params<double, Model>& out) {
  constexpr int kDof = Model::kDof;
  if (!p.is_object()) fail("params", "expected an object");
  rejectUnknownKeys(p, "params",
                    {"preset",         "K_trp",           "W1",           "K_obs",
                     "W_obs",          "K_mpb",           "W3",           "q_mpb",
                     "r_obs",          "T_itr",           "dt_itr",       "obstacle_band",
                     "limit_margin",   "K_lim",           "W_lim",        "damping_sigma",
                     "q_tolerance",    "early_exit_qdot", "obstacle_law", "solver",
                     "fast_iterations"});
  const auto has = [&](const char* k) { return p.contains(k); };
  const auto at = [&](const char* k) { return "params." + std::string(k); };
  out = preset == Preset::kPaper ? paperParams<double, Model>() : Params<double, Model>{};
  if (has("K_trp")) out.K_trp = matrix<6>(p["K_trp"], at("K_trp"));
  if (has("W1")) out.W1 = matrix<6>(p["W1"], at("W1"));
  if (has("K_obs")) out.K_obs = matrix<3>(p["K_obs"], at("K_obs"));
  if (has("W_obs")) out.W_obs = matrix<3>(p["W_obs"], at("W_obs"));
  if (has("K_mpb")) out.K_mpb = matrix<kDof>(p["K_mpb"], at("K_mpb"));
  if (has("W3")) out.W3 = matrix<kDof>(p["W3"], at("W3"));
  if (has("q_mpb")) out.q_mpb = vector<kDof>(p["q_mpb"], at("q_mpb"));
  const std::pair<const char*, double*> scalars[] = {
      {"r_obs", &out.r_obs},
      {"T_itr", &out.T_itr},
      {"dt_itr", &out.dt_itr},
      {"obstacle_band", &out.obstacle_band},
      {"limit_margin", &out.limit_margin},
      {"K_lim", &out.K_lim},
      {"W_lim", &out.W_lim},
      {"damping_sigma", &out.damping_sigma},
      {"q_tolerance", &out.q_tolerance},
      {"early_exit_qdot", &out.early_exit_qdot},
  };
  for (const auto& [key, target] : scalars) {
    if (has(key)) *target = number(p[key], at(key));
  }
  if (has("obstacle_law")) {
    const json& law = p["obstacle_law"];
    if (law == "paper") {
      out.obstacle_law = ObstacleLaw::kPaper;
    } else if (law == "smooth") {
      out.obstacle_law = ObstacleLaw::kSmooth;
    } else {
      fail(at("obstacle_law"), "expected \"paper\" or \"smooth\"");
    }
  }
  if (has("solver")) {
    const json& solver = p["solver"];
    if (solver == "euler") {
      out.solver = Solver::kEuler;
    } else if (solver == "fast") {
      out.solver = Solver::kFast;
    } else {
      fail(at("solver"), "expected \"euler\" or \"fast\"");
    }
  }
  if (has("fast_iterations")) {
    const json& n = p["fast_iterations"];
    if (!n.is_number_integer() || n.get<long long>() < 1 ||
        n.get<long long>() > kMaxFastIterations) {
      fail(at("fast_iterations"),
           "expected an integer from 1 to " + std::to_string(kMaxFastIterations));
    }
    out.fast_iterations = n.get<int>();
  }
  // The fast solver minimises the smooth law's potential (fastSolverApplies):
  // say which field is in the way rather than "rejected by the planner".
  if (out.solver == Solver::kFast && out.obstacle_law != ObstacleLaw::kSmooth) {
    fail(has("solver") ? at("solver") : at("obstacle_law"),
         "the paper's law needs \"solver\": \"euler\" (the default solver, \"fast\", "
         "needs \"obstacle_law\": \"smooth\"; \"preset\": \"paper\" sets both)");
  }
  if (out.solver == Solver::kFast && !fastSolverApplies(out)) {
    fail(at("solver"),
         "\"fast\" needs scalar-like gains (W1 K_trp, W_obs K_obs, W3 K_mpb symmetric, "
         "W_obs K_obs a multiple of the identity)");
  }
  const Status s = validateParams(out);
  if (s != Status::kOk) {
    fail("params",
         std::string("rejected by the planner for the ") + Model::kName + " (" + toString(s) + ")");
  }
}

/// Robot r's own q_mpb, checked against its model's limits.
template <typename Model>
void parseRobotQMpb(const json& robot, const std::string& f, Scenario& s, std::size_t r) {
  s.q_mpb[r] = vector<Model::kDof>(robot["q_mpb"], f + ".q_mpb");
  s.has_q_mpb[r] = true;
  if (validateJoints<double, Model>(s.q_mpb[r], 0.0) != Status::kOk) {
    fail(f + ".q_mpb", std::string("outside the ") + Model::kName + "'s joint limits");
  }
}

template <typename Model>
void parseRobotJoints(const json& robot, const std::string& f, Scenario& s, std::size_t r) {
  const double tolerance = s.paramsOf<Model>(static_cast<int>(r)).q_tolerance;
  s.q[r] = vector<Model::kDof>(required(robot, "q", f), f + ".q");
  if (validateJoints<double, Model>(s.q[r], tolerance) != Status::kOk) {
    fail(f + ".q", std::string("outside the ") + Model::kName + "'s joint limits");
  }
}

ArmModel robotModel(const json& robot, const std::string& f) {
  if (!robot.is_object() || !robot.contains("model")) return ArmModel::kPanda;
  const json& name = robot["model"];
  ArmModel model = ArmModel::kPanda;
  if (!name.is_string() || !armModelFromName(name.get<std::string>(), model)) {
    fail(f + ".model", std::string("expected one of ") + kArmModelNames);
  }
  return model;
}

}  // namespace

Scenario parseScenario(const json& doc) {
  if (!doc.is_object()) fail("scenario", "expected a JSON object");
  rejectUnknownKeys(doc, "", {"preset", "params", "object_goal", "obstacles", "robots"});
  Scenario s;
  s.w_T_goal = pose(required(doc, "object_goal", ""), "object_goal");
  if (doc.contains("obstacles")) {
    const json& list = doc["obstacles"];
    if (!list.is_array()) fail("obstacles", "expected a list");
    if (list.size() > kMaxObstacles) {
      fail("obstacles", "at most " + std::to_string(kMaxObstacles) + " obstacles");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string f = "obstacles[" + std::to_string(i) + "]";
      rejectUnknownKeys(list[i], f, {"p", "dir"});
      const Vec3<double> p = vector<3>(required(list[i], "p", f), f + ".p");
      if (list[i].contains("dir")) {
        const Vec3<double> d = vector<3>(list[i]["dir"], f + ".dir");
        if (d.norm() < 1e-9) fail(f + ".dir", "a line needs a non-zero direction");
        (void)s.obstacles.push(Obstacle<double>::line(p, d));
      } else {
        (void)s.obstacles.push(Obstacle<double>::point(p));
      }
    }
  }
  const json& robots = required(doc, "robots", "");
  if (!robots.is_array() || robots.empty()) fail("robots", "expected a non-empty list");
  if (robots.size() > kMaxRobots)
    fail("robots", "at most " + std::to_string(kMaxRobots) + " robots");
  bool has_model[2] = {false, false};
  for (std::size_t r = 0; r < robots.size(); ++r) {
    s.model[r] = robotModel(robots[r], "robots[" + std::to_string(r) + "]");
    has_model[static_cast<int>(s.model[r])] = true;
  }
  // One q_mpb for arms of different kinematics means nothing: say where it goes.
  if (has_model[0] && has_model[1] && doc.contains("params") && doc["params"].is_object() &&
      doc["params"].contains("q_mpb")) {
    fail("params.q_mpb", "a mixed team gives q_mpb per robot (robots[i].q_mpb)");
  }
  const json no_params = json::object();
  const json& params = doc.contains("params") ? doc["params"] : no_params;
  const Preset preset = parsePreset(doc, params);
  if (has_model[0]) parseParams(params, preset, std::get<0>(s.model_params));
  if (has_model[1]) parseParams(params, preset, std::get<1>(s.model_params));
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const std::string f = "robots[" + std::to_string(r) + "]";
    rejectUnknownKeys(robots[r], f, {"base", "ee_T_obj", "q", "model", "q_mpb"});
    s.robots[r].w_T_b = pose(required(robots[r], "base", f), f + ".base");
    s.robots[r].ee_T_obj = pose(required(robots[r], "ee_T_obj", f), f + ".ee_T_obj");
    withArmModel(s.model[r], [&](auto model) {
      using Model = decltype(model);
      parseRobotJoints<Model>(robots[r], f, s, r);
      if (robots[r].contains("q_mpb")) parseRobotQMpb<Model>(robots[r], f, s, r);
    });
  }
  s.robot_count = static_cast<int>(robots.size());
  return s;
}

nlohmann::json poseToJson(const Transform<double>& T) {
  const Quat<double> q = quaternionFromRotation(T.R);
  return {{"p", {T.p.x(), T.p.y(), T.p.z()}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

nlohmann::json jointsToJson(const JointVector<double>& q) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < q.size(); ++i) out.push_back(q(i));
  return out;
}

}  // namespace coop::tools
