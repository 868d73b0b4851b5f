#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coop/planner.hpp"

namespace {

using nlohmann::json;

struct ProcessResult {
  int code = -1;
  std::string out;
  std::string err;
};

// Runs a command with `input` on stdin; captures stdout and stderr.
ProcessResult runProcess(const std::string& command, const std::string& input) {
  // Per process: ctest runs the tests of this file in parallel processes.
  const std::string stem = testing::TempDir() + "/coop_plan_" + std::to_string(getpid());
  const std::string in_file = stem + "_in.json";
  const std::string err_file = stem + "_err.txt";
  std::ofstream(in_file) << input;
  ProcessResult r;
  FILE* pipe = popen((command + " < " + in_file + " 2> " + err_file).c_str(), "r");
  if (pipe == nullptr) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_file);
  r.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  return r;
}

std::string scenarioFile(const std::string& name) {
  std::ifstream in(std::string(COOP_SCENARIO_DIR) + "/" + name);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string paperScenario() { return scenarioFile("paper_two_arms.json"); }

coop::Vec3<double> vec3(const json& v) {
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

TEST(CoopPlan, PlansThePaperScenarioAndEveryRobotHoldsTheAgreement) {
  const ProcessResult r = runProcess(COOP_PLAN_BIN, paperScenario());
  ASSERT_EQ(r.code, 0) << r.err;
  const json out = json::parse(r.out);
  ASSERT_EQ(out["robots"].size(), 2u);
  const coop::Vec3<double> agreed = vec3(out["T_obj_d"]["p"]);
  const coop::Vec3<double> p0 = vec3(out["robots"][0]["T_obj_d0"]["p"]);
  const coop::Vec3<double> p1 = vec3(out["robots"][1]["T_obj_d0"]["p"]);
  EXPECT_GT((p0 - p1).norm(), 0.01);                    // the stick moves robot 1's proposal
  EXPECT_LT((0.5 * (p0 + p1) - agreed).norm(), 1e-12);  // the agreement is their mean
  for (const auto& robot : out["robots"]) {
    EXPECT_LT((vec3(robot["T_obj"]["p"]) - agreed).norm(), 1e-3);
    EXPECT_EQ(robot["q_d"].size(), 7u);
    EXPECT_EQ(robot["q_d0"].size(), 7u);
    EXPECT_TRUE(robot["limits_ok"].get<bool>());
    EXPECT_EQ(robot["status"], "ok");
    EXPECT_GE(robot["local_cost"]["trp"].get<double>(), 0.0);
    EXPECT_TRUE(robot["convergence"].contains("local_qdot"));
  }
}

template <typename Model>
bool withinModelLimits(const json& q) {
  for (std::size_t i = 0; i < static_cast<std::size_t>(Model::kDof); ++i) {
    const double x = q[i].get<double>();
    if (!(x >= Model::kQMin[i] && x <= Model::kQMax[i])) return false;
  }
  return true;
}

// The mixed teams: a Panda and an iiwa 14; two Pandas and an iiwa. Each robot
// plans with its own model, they exchange only object poses, and after
// GroupOptim each holds the agreed pose within the all-Panda scenario's bound.
TEST(CoopPlan, MixedTeamsAgreeAndEveryArmHoldsTheAgreementWithinItsOwnLimits) {
  const std::pair<const char*, std::vector<std::string>> teams[] = {
      {"mixed_two_arms.json", {"panda", "iiwa14"}},
      {"mixed_three_arms.json", {"panda", "panda", "iiwa14"}},
  };
  for (const auto& [file, models] : teams) {
    const ProcessResult r = runProcess(COOP_PLAN_BIN, scenarioFile(file));
    ASSERT_EQ(r.code, 0) << file << ": " << r.err;
    const json out = json::parse(r.out);
    ASSERT_EQ(out["robots"].size(), models.size()) << file;
    const coop::Vec3<double> agreed = vec3(out["T_obj_d"]["p"]);
    coop::Vec3<double> mean = coop::Vec3<double>::Zero();
    for (const auto& robot : out["robots"]) mean += vec3(robot["T_obj_d0"]["p"]);
    mean /= static_cast<double>(models.size());
    EXPECT_LT((mean - agreed).norm(), 1e-12) << file;
    // The stick near robot 1's elbow moves its proposal away from the others'.
    EXPECT_GT(
        (vec3(out["robots"][0]["T_obj_d0"]["p"]) - vec3(out["robots"][1]["T_obj_d0"]["p"])).norm(),
        0.01)
        << file;
    for (std::size_t k = 0; k < models.size(); ++k) {
      const json& robot = out["robots"][k];
      EXPECT_EQ(robot["model"], models[k]) << file << " robot " << k;
      EXPECT_EQ(robot["status"], "ok") << file << " robot " << k;
      EXPECT_LT((vec3(robot["T_obj"]["p"]) - agreed).norm(), 1e-3) << file << " robot " << k;
      const bool inside = models[k] == "iiwa14"
                              ? withinModelLimits<coop::Iiwa14Model>(robot["q_d"]) &&
                                    withinModelLimits<coop::Iiwa14Model>(robot["q_d0"])
                              : withinModelLimits<coop::PandaModel>(robot["q_d"]) &&
                                    withinModelLimits<coop::PandaModel>(robot["q_d0"]);
      EXPECT_TRUE(inside) << file << " robot " << k;
      EXPECT_TRUE(robot["limits_ok"].get<bool>()) << file << " robot " << k;
    }
  }
}

TEST(CoopPlan, APandaIsTheDefaultModel) {
  json doc = json::parse(paperScenario());
  for (auto& robot : doc["robots"]) robot["model"] = "panda";
  const ProcessResult a = runProcess(COOP_PLAN_BIN, paperScenario());
  const ProcessResult b = runProcess(COOP_PLAN_BIN, doc.dump());
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(CoopPlan, ARobotsOwnQMpbIsItsJointSpaceTarget) {
  // The iiwa alone, its goal where it already holds the object: it moves
  // only towards its own q_mpb, which here differs from the model's in A1.
  json doc = json::parse(scenarioFile("mixed_two_arms.json"));
  json robot = doc["robots"][1];
  doc["robots"] = json::array({robot});
  doc.erase("obstacles");
  doc["params"]["T_itr"] = 30;
  json q_mpb = robot["q"];
  q_mpb[0] = 0.3;
  doc["robots"][0]["q_mpb"] = q_mpb;
  const ProcessResult r = runProcess(COOP_PLAN_BIN, doc.dump());
  ASSERT_EQ(r.code, 0) << r.err;
  const json out = json::parse(r.out);
  const double a1 = out["robots"][0]["q_d0"][0].get<double>();
  EXPECT_GT(a1, 0.05);  // pulled towards 0.3 against the transport term
  EXPECT_LT(a1, 0.3);
}

TEST(CoopPlan, ReadsAFileArgumentLikeStdin) {
  const ProcessResult a = runProcess(COOP_PLAN_BIN, paperScenario());
  const ProcessResult b =
      runProcess(std::string(COOP_PLAN_BIN) + " " + COOP_SCENARIO_DIR + "/paper_two_arms.json", "");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(CoopPlan, NumbersRoundTripExactly) {
  const ProcessResult r = runProcess(COOP_PLAN_BIN, paperScenario());
  ASSERT_EQ(r.code, 0);
  const json out = json::parse(r.out);
  const double x = out["robots"][0]["q_d"][1].get<double>();
  char text[64];
  std::snprintf(text, sizeof text, "%.17g", x);
  EXPECT_EQ(std::stod(text), x);
  EXPECT_NE(r.out.find(std::to_string(x).substr(0, 6)), std::string::npos);
}

struct BadCase {
  const char* what;
  std::function<void(json&)> mutate;
  const char* field;  // must appear in the one-line error
};

TEST(CoopPlan, TheFreeTextKeysNameAndDescriptionAreAllowedAnywhere) {
  json doc = json::parse(paperScenario());
  doc["name"] = "x";
  doc["params"]["description"] = "the smooth law";
  doc["robots"][0]["name"] = "left arm";
  const ProcessResult r = runProcess(COOP_PLAN_BIN, doc.dump());
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(CoopPlan, BadInputGetsAOneLineErrorNamingTheFieldAndExitCode2) {
  const std::vector<BadCase> cases = {
      {"missing goal", [](json& j) { j.erase("object_goal"); }, "object_goal"},
      {"missing robots", [](json& j) { j.erase("robots"); }, "robots"},
      {"short q", [](json& j) { j["robots"][1]["q"].erase(6); }, "robots[1].q"},
      {"string in q", [](json& j) { j["robots"][0]["q"][2] = "x"; }, "robots[0].q[2]"},
      {"huge number", [](json& j) { j["robots"][0]["base"]["p"][0] = 12345.678; },
       "robots[0].base.p[0]"},
      {"q outside limits", [](json& j) { j["robots"][0]["q"][3] = 0.5; }, "robots[0].q"},
      {"non-unit quaternion",
       [](json& j) {
         j["object_goal"]["q"] = {1, 1, 0, 0};
       },
       "object_goal.q"},
      {"bad matrix",
       [](json& j) {
         j["params"]["W3"] = {1, 2};
       },
       "params.W3"},
      {"negative weight", [](json& j) { j["params"]["W_obs"] = -3; }, "params"},
      {"zero step", [](json& j) { j["params"]["dt_itr"] = 0; }, "params"},
      {"unknown law", [](json& j) { j["params"]["obstacle_law"] = "magic"; },
       "params.obstacle_law"},
      {"unknown solver", [](json& j) { j["params"]["solver"] = "newton"; }, "params.solver"},
      {"solver not a string", [](json& j) { j["params"]["solver"] = 1; }, "params.solver"},
      {"fast solver with the paper law",
       [](json& j) {
         j["params"]["solver"] = "fast";
         j["params"]["obstacle_law"] = "paper";
       },
       "params.solver"},
      {"fast iterations above the cap",
       [](json& j) { j["params"]["fast_iterations"] = coop::kMaxFastIterations + 1; },
       "params.fast_iterations"},
      {"fractional fast iterations", [](json& j) { j["params"]["fast_iterations"] = 2.5; },
       "params.fast_iterations"},
      {"line without direction",
       [](json& j) {
         j["obstacles"][0]["dir"] = {0, 0, 0};
       },
       "obstacles[0].dir"},
      {"pose without p", [](json& j) { j["robots"][1]["ee_T_obj"].erase("p"); },
       "robots[1].ee_T_obj.p"},
      // Strict keys: a typo is an error naming the key and its path, never
      // a silent default (the run would use the paper's law).
      {"misspelt param", [](json& j) { j["params"]["obstacle_lwa"] = "smooth"; },
       "params.obstacle_lwa: unknown key"},
      {"unknown top-level key", [](json& j) { j["obstacle"] = json::array(); },
       "obstacle: unknown key"},
      {"unknown robot key", [](json& j) { j["robots"][1]["qq"] = 1; }, "robots[1].qq: unknown key"},
      {"unknown pose key", [](json& j) { j["object_goal"]["R"] = 1; },
       "object_goal.R: unknown key"},
      {"unknown obstacle key", [](json& j) { j["obstacles"][0]["radius"] = 0.1; },
       "obstacles[0].radius: unknown key"},
      {"unknown model", [](json& j) { j["robots"][1]["model"] = "ur5"; }, "robots[1].model"},
      {"model not a string", [](json& j) { j["robots"][0]["model"] = 1; }, "robots[0].model"},
      // Inside the Panda's range of A4, outside the iiwa's (+-120 deg).
      {"q outside the iiwa's limits",
       [](json& j) {
         j["robots"][1]["model"] = "iiwa14";
         j["robots"][1]["q"] = {0, 0.38, 0, -2.5, 0, 1.6, 0};
       },
       "robots[1].q: outside the iiwa14's joint limits"},
      {"one q_mpb for a mixed team",
       [](json& j) {
         j["robots"][1]["model"] = "iiwa14";
         j["robots"][1]["q"] = {0, 0.38, 0, -1.16, 0, 1.6, 0};
         j["params"]["q_mpb"] = j["robots"][0]["q"];
       },
       "params.q_mpb: a mixed team"},
      {"robot q_mpb outside its limits",
       [](json& j) {
         j["robots"][0]["q_mpb"] = j["robots"][0]["q"];
         j["robots"][0]["q_mpb"][3] = 0.5;
       },
       "robots[0].q_mpb"},
  };
  for (const BadCase& c : cases) {
    json doc = json::parse(paperScenario());
    c.mutate(doc);
    const std::string text = doc.dump();
    std::string input = text;
    const std::size_t mark = input.find("12345.678");  // JSON has no literal beyond double range
    if (mark != std::string::npos) input.replace(mark, 9, "1e400");
    const ProcessResult r = runProcess(COOP_PLAN_BIN, input);
    EXPECT_EQ(r.code, 2) << c.what;
    EXPECT_TRUE(r.out.empty()) << c.what;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.what << ": " << r.err;
  }
}

std::string withParams(const json& extra) {
  json doc = json::parse(paperScenario());
  for (const auto& [key, value] : extra.items()) doc["params"][key] = value;
  return doc.dump();
}

TEST(CoopPlan, TheFastSolverOnTheSmoothLawIsTheDefault) {
  const ProcessResult a = runProcess(COOP_PLAN_BIN, paperScenario());
  const ProcessResult b =
      runProcess(COOP_PLAN_BIN, withParams({{"obstacle_law", "smooth"}, {"solver", "fast"}}));
  const ProcessResult c = runProcess(COOP_PLAN_BIN, withParams({{"preset", "default"}}));
  const ProcessResult euler = runProcess(COOP_PLAN_BIN, withParams({{"solver", "euler"}}));
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  ASSERT_EQ(c.code, 0) << c.err;
  ASSERT_EQ(euler.code, 0) << euler.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(a.out, c.out);
  EXPECT_NE(a.out, euler.out);  // the 5 s Euler loop has not settled where the solver stops
}

TEST(CoopPlan, ThePaperPresetIsThePapersLawWithItsEulerLoop) {
  // The smooth law in the params and the paper preset at the top level: the
  // preset sets the law and the solver, the params keys given override it.
  json smooth = json::parse(withParams({{"obstacle_law", "smooth"}}));
  smooth["preset"] = "paper";
  const ProcessResult overridden = runProcess(COOP_PLAN_BIN, smooth.dump());
  const ProcessResult spelt =
      runProcess(COOP_PLAN_BIN, withParams({{"obstacle_law", "smooth"}, {"solver", "euler"}}));
  ASSERT_EQ(overridden.code, 0) << overridden.err;
  EXPECT_EQ(overridden.out, spelt.out);
  const ProcessResult paper = runProcess(COOP_PLAN_BIN, withParams({{"preset", "paper"}}));
  const ProcessResult paper_spelt =
      runProcess(COOP_PLAN_BIN, withParams({{"obstacle_law", "paper"}, {"solver", "euler"}}));
  ASSERT_EQ(paper.code, 0) << paper.err;
  EXPECT_EQ(paper.out, paper_spelt.out);
  EXPECT_NE(paper.out, spelt.out);  // the two laws differ here (the stick is within r_obs)
  // A fast solver on the smooth law under the paper preset: both keys win.
  const ProcessResult fast =
      runProcess(COOP_PLAN_BIN,
                 withParams({{"preset", "paper"}, {"obstacle_law", "smooth"}, {"solver", "fast"}}));
  const ProcessResult fast_spelt =
      runProcess(COOP_PLAN_BIN, withParams({{"obstacle_law", "smooth"}, {"solver", "fast"}}));
  ASSERT_EQ(fast.code, 0) << fast.err;
  EXPECT_EQ(fast.out, fast_spelt.out);
}

TEST(CoopPlan, BadPresetsAreOneLineErrors) {
  const struct {
    json doc;
    const char* field;
  } cases[] = {
      {json::parse(withParams({{"preset", "fast"}})), "params.preset: expected"},
      {json::parse(withParams({{"preset", 1}})), "params.preset: expected"},
      {json::parse(withParams({{"obstacle_law", "paper"}, {"solver", "fast"}})), "params.solver"},
  };
  for (const auto& c : cases) {
    const ProcessResult r = runProcess(COOP_PLAN_BIN, c.doc.dump());
    EXPECT_EQ(r.code, 2) << c.doc.dump();
    EXPECT_NE(r.err.find(c.field), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  json both = json::parse(withParams({{"preset", "paper"}}));
  both["preset"] = "default";
  const ProcessResult r = runProcess(COOP_PLAN_BIN, both.dump());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("params.preset: differs"), std::string::npos) << r.err;
}

TEST(CoopPlan, TheFastSolverReachesTheStationaryPointOfTheLongEulerRun) {
  const ProcessResult fast =
      runProcess(COOP_PLAN_BIN, withParams({{"obstacle_law", "smooth"}, {"solver", "fast"}}));
  ASSERT_EQ(fast.code, 0) << fast.err;
  const ProcessResult euler = runProcess(
      COOP_PLAN_BIN, withParams({{"obstacle_law", "smooth"}, {"solver", "euler"}, {"T_itr", 50}}));
  ASSERT_EQ(euler.code, 0) << euler.err;
  const json f = json::parse(fast.out);
  const json e = json::parse(euler.out);
  ASSERT_EQ(f["robots"].size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    const json& fr = f["robots"][r];
    const json& er = e["robots"][r];
    EXPECT_EQ(fr["status"], "ok");
    EXPECT_LT(fr["convergence"]["local_qdot"].get<double>(), 1e-8);
    EXPECT_LT(fr["convergence"]["group_qdot"].get<double>(), 1e-8);
    // The long Euler run has settled too (measured), so the two agree.
    ASSERT_LT(er["convergence"]["local_qdot"].get<double>(), 1e-8);
    ASSERT_LT(er["convergence"]["group_qdot"].get<double>(), 1e-8);
    for (std::size_t i = 0; i < 7; ++i) {
      EXPECT_NEAR(fr["q_d0"][i].get<double>(), er["q_d0"][i].get<double>(), 1e-4);
      EXPECT_NEAR(fr["q_d"][i].get<double>(), er["q_d"][i].get<double>(), 1e-4);
    }
  }
}

TEST(CoopPlan, MalformedJsonAndMissingFilesAreReported) {
  const ProcessResult a = runProcess(COOP_PLAN_BIN, "{\"robots\": [");
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.err.find("malformed JSON"), std::string::npos);
  const ProcessResult b =
      runProcess(std::string(COOP_PLAN_BIN) + " /nonexistent/scenario.json", "");
  EXPECT_EQ(b.code, 2);
  EXPECT_NE(b.err.find("cannot open"), std::string::npos);
}

TEST(CoopKin, PrintsTheReadyPoseAndRejectsBadJointsWithExitCode2) {
  const ProcessResult ok = runProcess(COOP_KIN_BIN, "");
  ASSERT_EQ(ok.code, 0);
  EXPECT_NE(ok.out.find("0.306891"), std::string::npos);
  EXPECT_NE(ok.out.find("0.486882"), std::string::npos);
  for (const char* args : {" 1 2 3", " 0 0 x -1 0 0 0", " 0 0 0 0 0 0 0", " --bogus"}) {
    const ProcessResult bad = runProcess(std::string(COOP_KIN_BIN) + args, "");
    EXPECT_EQ(bad.code, 2) << args;
    EXPECT_NE(bad.err.find("coop-kin:"), std::string::npos) << args;
  }
}

}  // namespace
