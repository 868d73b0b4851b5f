// coop-sim: the paper's experiment in physics. See host_sim/sim/README.md.
#include <unistd.h>

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "coop/cli/cli.hpp"
#include "experiment.hpp"
#include "routine.hpp"
#include "sim_error.hpp"
#include "summary.hpp"

namespace {

namespace fs = std::filesystem;
using coop::sim::SimError;

std::string defaultRunDir() {
  char stamp[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string("sim-runs/") + stamp;
}

std::string besideThisProgram(const std::string& name) {
  char self[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return name;
  self[n] = '\0';
  return (fs::path(self).parent_path() / name).string();
}

bool wholeMilliseconds(double ms) { return std::round(ms) == ms; }

}  // namespace

int main(int argc, char** argv) {
  std::string routine_path = std::string(COOP_SIM_DATA_DIR) + "/routines/paper.json";
  std::string object = "stud";
  std::string team = "panda,panda";
  std::string modes = "both";
  std::string scalar = "double";
  std::string out_dir;
  std::string hub_program = besideThisProgram("coop-hub");
  bool live = false, no_plots = false, quiet = false;
  double period_ms = 10, latency_ms = 3, smoothing_ms = 100, kill_at = -1, down_s = 1;

  coop::cli::App app("coop-sim",
                     "The paper's experiment in MuJoCo: a team of arms (two Pandas by default) "
                     "carry an object while a stick "
                     "moves past them; every robot runs its firmware node, the hub averages the "
                     "proposals and reads the virtual Hokuyo; the internal load is measured.");
  app.option("--routine", routine_path, "the stick's routine (JSON; default: the paper's)").file();
  app.option("--object", object, "stud (rigid steel stud, default) or tube (elastic tube)")
      .choices({"stud", "tube"});
  app.option("--team", team,
             "the robots' models, robot 1 first, comma-separated: panda or iiwa14 (default "
             "panda,panda: the paper's team; e.g. panda,iiwa14 or panda,panda,iiwa14)");
  app.option("--modes", modes, "both (default), coordinated or uncoordinated")
      .choices({"both", "coordinated", "uncoordinated"});
  app.flag("--live", live,
           "the real coop-hub process over UDP and the SCIP path, in real time (default: "
           "lockstep, the hub in memory on simulated time)");
  app.option("--hub", hub_program, "the coop-hub executable for --live (default: beside coop-sim)")
      .file();
  app.option("--kill-hub-at", kill_at, "--live: kill the hub S seconds into each run")
      .range(0, 3600);
  app.option("--hub-down", down_s, "... and start it again S seconds later (default 1)")
      .range(0.01, 60);
  app.option("--scalar", scalar,
             "double (default) or float: every robot's firmware in float, compared with a double "
             "run in the summary")
      .choices({"double", "float"});
  app.option("--period-ms", period_ms, "planner cycle [ms] (default 10)").range(1, 1000);
  app.option("--latency-ms", latency_ms,
             "lockstep: a cycle's reference applies N ms after it starts (default 3)")
      .range(0, 999);
  app.option("--smoothing-ms", smoothing_ms,
             "every robot reaches each new reference in N ms (default 100)")
      .range(1, 2000);
  app.option("--out", out_dir, "the run folder (default: sim-runs/<date-time>); must not exist")
      .file();
  app.flag("--no-plots", no_plots, "skip the plots (python3-matplotlib)");
  app.flag("--quiet", quiet, "no progress lines");
  app.footer(
      "exit status: 0 done, 2 bad input (an option, a routine, a file, a model MuJoCo refuses, a "
      "hub that does not start), 1 any other failure");
  if (const auto rc = app.parse(argc, argv)) return *rc;
  if (app.given("--kill-hub-at") && !live) return app.fail("--kill-hub-at needs --live");
  if (!wholeMilliseconds(period_ms) || !wholeMilliseconds(latency_ms))
    return app.fail("--period-ms and --latency-ms take whole milliseconds");
  if (latency_ms >= period_ms) return app.fail("--latency-ms must be shorter than --period-ms");
  if (smoothing_ms < period_ms) return app.fail("--smoothing-ms must be at least --period-ms");
  if (live && ::access(hub_program.c_str(), X_OK) != 0)
    return app.fail("the hub program " + hub_program +
                    " is missing (build coop-hub or pass --hub)");
  std::vector<coop::sim::ArmModel> models;
  try {
    models = coop::sim::parseTeam(team);
  } catch (const SimError& e) {
    return app.fail(std::string("--team: ") + e.what());
  }
  if (object == "tube" && models.size() != 2)
    return app.fail("the elastic tube is held by exactly two robots (--team)");
  if (scalar == "float")
    for (const coop::sim::ArmModel m : models)
      if (m != coop::sim::ArmModel::kPanda)
        return app.fail("--scalar float: the float firmware is built for the Panda only");
  if (out_dir.empty()) out_dir = defaultRunDir();
  if (fs::exists(out_dir))
    return app.fail("the run folder " + out_dir + " exists already (choose another --out)");
  const bool plots = !no_plots;
  coop::sim::Routine routine;
  try {
    routine = coop::sim::Routine::fromFile(routine_path);
  } catch (const SimError& e) {
    std::fprintf(stderr, "coop-sim: %s\n", e.what());
    return 2;
  }

  // Everything goes into a staging folder that becomes the run folder only
  // when the run is complete: a failed run leaves nothing half-written.
  const std::string staging = out_dir + ".partial";
  std::error_code ec;
  fs::remove_all(staging, ec);
  fs::create_directories(staging, ec);
  if (ec) {
    std::fprintf(stderr, "coop-sim: cannot create %s: %s\n", staging.c_str(), ec.message().c_str());
    return 2;
  }
  const std::string staging_abs = fs::absolute(staging).string();
  fs::copy_file(routine_path, staging + "/routine.json", ec);

  coop::sim::ExperimentOptions opt;
  opt.team = models;
  opt.object = object == "stud" ? coop::sim::ObjectKind::kStud : coop::sim::ObjectKind::kTube;
  opt.live = live;
  opt.use_float = scalar == "float";
  opt.period_s = period_ms / 1000.0;
  opt.latency_s = latency_ms / 1000.0;
  opt.smoothing_s = smoothing_ms / 1000.0;
  opt.work_dir = staging_abs;
  opt.hub_program = hub_program;
  opt.kill_hub_at_s = kill_at;
  opt.hub_down_s = down_s;
  if (!quiet)
    opt.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };

  std::vector<coop::sim::RunStats> runs;
  coop::sim::ScalarComparison comparison;
  try {
    std::vector<bool> which;
    if (modes != "uncoordinated") which.push_back(true);
    if (modes != "coordinated") which.push_back(false);
    for (const bool coordinated : which) {
      opt.coordinated = coordinated;
      const coop::sim::RunResult r = coop::sim::runExperiment(routine, opt);
      runs.push_back(r.stats);
      if (opt.use_float && coordinated) {
        coop::sim::ExperimentOptions ref = opt;
        ref.use_float = false;
        ref.work_dir = staging_abs + "/double-reference";
        fs::create_directories(ref.work_dir);
        comparison = coop::sim::compareTrajectories(
            r.trajectory, coop::sim::runExperiment(routine, ref).trajectory);
      }
    }
  } catch (const SimError& e) {
    // Bad input found on the way (a model MuJoCo refuses, a hub that cannot start).
    std::fprintf(stderr, "coop-sim: %s\n", e.what());
    fs::remove_all(staging, ec);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "coop-sim: the run failed: %s\n", e.what());
    fs::remove_all(staging, ec);
    return 1;
  }

  coop::sim::RunInfo info;
  info.routine = routine.name.empty() ? routine_path : routine.name;
  info.team = coop::sim::teamName(models);
  info.object = object;
  info.hub = live ? "live" : "lockstep";
  info.scalar = scalar;
  info.period_ms = period_ms;
  for (const auto& robot : coop::sim::teamLayout(models, opt.object).robots)
    info.bases.push_back(robot.w_T_b.p);
  std::ofstream(staging + "/summary.json") << coop::sim::summaryJson(info, runs, comparison);
  const std::string table = coop::sim::summaryTable(info, runs, comparison);
  std::ofstream(staging + "/summary.txt") << table;
  if (plots) {
    const std::string cmd =
        std::string(COOP_SIM_PYTHON) + " '" + COOP_SIM_DATA_DIR + "/plot_run.py' '" + staging + "'";
    if (std::system(cmd.c_str()) != 0)
      std::fprintf(
          stderr,
          "coop-sim: the plots failed (python3-matplotlib missing?); the CSVs are complete\n");
  }
  fs::rename(staging, out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "coop-sim: cannot move %s to %s: %s\n", staging.c_str(), out_dir.c_str(),
                 ec.message().c_str());
    return 1;
  }
  std::fputs(table.c_str(), stdout);
  std::printf("run folder: %s (summary.json, CSVs%s)\n", out_dir.c_str(), plots ? ", plots" : "");
  return 0;
}
