// coop-sim: the paper's experiment in physics. See host_sim/sim/README.md.
#include <getopt.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "experiment.hpp"
#include "routine.hpp"
#include "sim_error.hpp"
#include "summary.hpp"

namespace {

namespace fs = std::filesystem;
using coop::sim::SimError;

constexpr const char* kUsage =
    "usage: coop-sim [options]\n"
    "  The paper's experiment in MuJoCo: two Pandas carry an object while a stick\n"
    "  moves past them; every robot runs its firmware node, the hub averages the\n"
    "  proposals and reads the virtual Hokuyo; the internal load is measured.\n"
    "options:\n"
    "  --routine FILE     the stick's routine (JSON; default: the paper's one-minute routine)\n"
    "  --object KIND      stud (rigid steel stud, default) or tube (elastic tube)\n"
    "  --modes WHICH      both (default), coordinated or uncoordinated\n"
    "  --live             the real coop-hub process over UDP and the SCIP path, in real time\n"
    "                     (default: lockstep, the hub in memory on simulated time)\n"
    "  --hub PATH         the coop-hub executable for --live (default: beside coop-sim)\n"
    "  --kill-hub-at S    --live: kill the hub S seconds into each run ...\n"
    "  --hub-down S       ... and start it again S seconds later (default 1)\n"
    "  --scalar TYPE      double (default) or float: every robot's firmware in float,\n"
    "                     compared with a double run in the summary\n"
    "  --period-ms N      planner cycle (default 10)\n"
    "  --latency-ms N     lockstep: a cycle's reference applies N ms after it starts (default 3)\n"
    "  --smoothing-ms N   every robot reaches each new reference in N ms (default 100)\n"
    "  --out DIR          the run folder (default: sim-runs/<date-time>); must not exist\n"
    "  --no-plots         skip the plots (python3-matplotlib)\n"
    "  --quiet            no progress lines\n"
    "  --help, --version\n"
    "exit status: 0 done, 2 bad input (an option, a routine, a file, a model MuJoCo refuses,\n"
    "a hub that does not start), 1 any other failure\n";

[[noreturn]] void usageError(const std::string& what) {
  std::fprintf(stderr, "coop-sim: %s (coop-sim --help lists the options)\n", what.c_str());
  std::exit(2);
}

double number(const char* option, const char* text, double lo, double hi) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !std::isfinite(v) || v < lo || v > hi)
    usageError(std::string("bad value for ") + option + ": '" + text + "' (expected a number in [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "])");
  return v;
}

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

}  // namespace

int main(int argc, char** argv) {
  std::string routine_path = std::string(COOP_SIM_DATA_DIR) + "/routines/paper.json";
  std::string object = "stud";
  std::string modes = "both";
  std::string scalar = "double";
  std::string out_dir;
  std::string hub_program = besideThisProgram("coop-hub");
  bool live = false, plots = true, quiet = false;
  double period_ms = 10, latency_ms = 3, smoothing_ms = 100, kill_at = -1, down_s = 1;

  enum {
    kRoutine = 1000,
    kObject,
    kModes,
    kLive,
    kHub,
    kKill,
    kDown,
    kScalar,
    kPeriod,
    kLatency,
    kOut,
    kNoPlots,
    kQuiet,
    kHelp,
    kVersion,
    kSmoothing
  };
  static const option kOptions[] = {{"routine", required_argument, nullptr, kRoutine},
                                    {"object", required_argument, nullptr, kObject},
                                    {"modes", required_argument, nullptr, kModes},
                                    {"live", no_argument, nullptr, kLive},
                                    {"hub", required_argument, nullptr, kHub},
                                    {"kill-hub-at", required_argument, nullptr, kKill},
                                    {"hub-down", required_argument, nullptr, kDown},
                                    {"scalar", required_argument, nullptr, kScalar},
                                    {"period-ms", required_argument, nullptr, kPeriod},
                                    {"latency-ms", required_argument, nullptr, kLatency},
                                    {"out", required_argument, nullptr, kOut},
                                    {"no-plots", no_argument, nullptr, kNoPlots},
                                    {"quiet", no_argument, nullptr, kQuiet},
                                    {"help", no_argument, nullptr, kHelp},
                                    {"version", no_argument, nullptr, kVersion},
                                    {"smoothing-ms", required_argument, nullptr, kSmoothing},
                                    {nullptr, 0, nullptr, 0}};
  opterr = 0;
  int c = 0;
  while ((c = getopt_long(argc, argv, ":", kOptions, nullptr)) != -1) {
    switch (c) {
      case kRoutine:
        routine_path = optarg;
        break;
      case kObject:
        object = optarg;
        break;
      case kModes:
        modes = optarg;
        break;
      case kLive:
        live = true;
        break;
      case kHub:
        hub_program = optarg;
        break;
      case kKill:
        kill_at = number("--kill-hub-at", optarg, 0, 3600);
        break;
      case kDown:
        down_s = number("--hub-down", optarg, 0.01, 60);
        break;
      case kScalar:
        scalar = optarg;
        break;
      case kPeriod:
        period_ms = number("--period-ms", optarg, 1, 1000);
        break;
      case kLatency:
        latency_ms = number("--latency-ms", optarg, 0, 999);
        break;
      case kOut:
        out_dir = optarg;
        break;
      case kSmoothing:
        smoothing_ms = number("--smoothing-ms", optarg, 1, 2000);
        break;
      case kNoPlots:
        plots = false;
        break;
      case kQuiet:
        quiet = true;
        break;
      case kHelp:
        std::fputs(kUsage, stdout);
        return 0;
      case kVersion:
        std::printf("coop-sim %s\n", COOP_VERSION_STRING);
        return 0;
      case ':':
        usageError(std::string("missing value for ") + argv[optind - 1]);
      default:
        usageError(std::string("unknown option ") + argv[optind - 1]);
    }
  }
  if (optind != argc) usageError(std::string("unexpected argument '") + argv[optind] + "'");
  if (object != "stud" && object != "tube")
    usageError("bad value for --object: '" + object + "' (expected stud or tube)");
  if (modes != "both" && modes != "coordinated" && modes != "uncoordinated")
    usageError("bad value for --modes: '" + modes +
               "' (expected both, coordinated or uncoordinated)");
  if (scalar != "double" && scalar != "float")
    usageError("bad value for --scalar: '" + scalar + "' (expected double or float)");
  if (kill_at >= 0 && !live) usageError("--kill-hub-at needs --live");
  if (std::round(period_ms) != period_ms || std::round(latency_ms) != latency_ms)
    usageError("--period-ms and --latency-ms take whole milliseconds");
  if (latency_ms >= period_ms) usageError("--latency-ms must be shorter than --period-ms");
  if (smoothing_ms < period_ms) usageError("--smoothing-ms must be at least --period-ms");
  if (live && ::access(hub_program.c_str(), X_OK) != 0)
    usageError("the hub program " + hub_program + " is missing (build coop-hub or pass --hub)");
  if (out_dir.empty()) out_dir = defaultRunDir();
  if (fs::exists(out_dir))
    usageError("the run folder " + out_dir + " exists already (choose another --out)");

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
  info.object = object;
  info.hub = live ? "live" : "lockstep";
  info.scalar = scalar;
  info.period_ms = period_ms;
  for (const auto& robot : coop::sim::paperLayout(opt.object).robots)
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
