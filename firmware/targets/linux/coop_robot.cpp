// coop-robot: one robot node over UDP against a kinematic stand-in of the arm
// (the joint reference of each cycle is the next measured q). For demos and
// the loopback integration tests; the MuJoCo simulator drives the same node.
//
// usage: coop-robot --hub HOST:PORT --id N --key FILE [options]   (see --help)
#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include "coop/cli/cli.hpp"
#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/jacobian.hpp"
#include "coop/kinematics/points_of_interest.hpp"
#include "coop/linux/key_file.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/linux/udp_transport.hpp"
#include "coop/node/robot_node.hpp"
#include "robot_planners.hpp"

namespace {

std::atomic<bool> g_stop{false};
void onSignal(int) { g_stop.store(true); }

struct Options {
  std::string hub_host = "127.0.0.1";
  std::uint16_t hub_port = 0;
  int id = 0;
  std::string key_file;
  long cycles = 0;  // 0: until SIGINT/SIGTERM
  double period_ms = 10.0;
  double deadline_ms = 5.0;
  double hold_ms = 50.0;
  std::string log_file;
  std::string status_file;  // --status: a small JSON snapshot, rewritten every status_ms
  double status_ms = 100.0;
  std::string planner = coop::linux_target::kDefaultPlanner;
  std::string model = coop::linux_target::kDefaultModel;
  std::string preset = coop::linux_target::kDefaultPreset;  // --preset: default | paper
  double horizon_s = 0.0;                // --horizon-s: planning horizon T_itr (0: the paper's 5 s)
  int team_count = 0;                    // --team: the paper's set-up for this many robots
  int team_index = 0;                    //   and this robot's place in it
  std::vector<std::string> team_models;  // --team-models: every robot's model (mixed teams)
  double base[4] = {0, 0, 0, 0};         // w_T_b: x y z [m], yaw [rad]
  double grasp[3] = {0, 0, 0};           // ee_T_obj translation [m]
  double goal_offset[3] = {0, 0, 0};     // goal = initial object pose + offset [m]
  double q0[7] = {0, 0, 0, 0, 0, 0, 0};  // --q0 (default: the model's ready pose)
  bool q0_given = false;
};

/// Parses the command line into o. Returns the exit status when the program
/// should stop (0 after --help/--version, 2 on misuse), nothing otherwise.
std::optional<int> parseArgs(int argc, char** argv, Options& o) {
  coop::cli::App app("coop-robot",
                     "One robot node of a coop team over UDP, against a kinematic stand-in\n"
                     "of the arm (each cycle's joint reference becomes the next measured q).");
  std::string hub;
  double team[2] = {0, 0};
  app.option("--hub", hub, "the hub's HOST:PORT").required().check([](const std::string& v) {
    const auto colon = v.rfind(':');
    if (colon == std::string::npos || colon == 0) return std::string("expected HOST:PORT");
    char* end = nullptr;
    const long port = std::strtol(v.c_str() + colon + 1, &end, 10);
    if (*end != '\0' || end == v.c_str() + colon + 1 || port < 1 || port > 65535)
      return std::string("'") + v.substr(colon + 1) + "' is not a port (1..65535)";
    return std::string();
  });
  app.option("--id", o.id, "this robot's id (1..255)").required().range(1, 255);
  app.option("--key", o.key_file, "the pre-shared key file (coop-keygen)").required().file();
  app.option("--cycles", o.cycles, "stop after N cycles (default: run until SIGINT/SIGTERM)")
      .range(0, 1e15);
  app.option("--period-ms", o.period_ms, "cycle period [ms] (default 10)").range(0.1, 10000);
  app.option("--deadline-ms", o.deadline_ms,
             "wait for the cycle's agreement at most D ms (default 5)")
      .range(0.01, 10000);
  app.option("--hold-ms", o.hold_ms, "report holding after H ms without agreement (default 50)")
      .range(0.01, 100000);
  app.numbers("--team", team, 2,
              "'N I': the paper's set-up for N robots (2: Section 5.1; more: on a circle),\n"
              "this robot at index I (0-based), every robot of this --model: sets base and grasp");
  app.numbers("--base", o.base, 4,
              "'X Y Z YAW' robot base in the world [m, rad] (default 0 0 0 0)");
  app.numbers("--grasp", o.grasp, 3, "'X Y Z' object origin in the TCP frame [m] (default 0 0 0)");
  app.numbers("--goal-offset", o.goal_offset, 3,
              "'X Y Z' goal = initial object pose moved by this [m]");
  app.numbers("--q0", o.q0, 7,
              "'Q1 ... Q7' initial joints [rad] (default: the model's ready pose q_mpb)");
  std::string team_models;
  app.option("--team-models", team_models,
             "'M1,...,MN': with --team, the model of every robot of the team in order\n"
             "(a mixed team, e.g. panda,iiwa14; default: all of this --model)");
  app.option("--model", o.model, COOP_ROBOT_MODEL_HELP)
      .choices({coop::PandaModel::kName, coop::Iiwa14Model::kName});
  app.option("--planner", o.planner, COOP_ROBOT_PLANNER_HELP).choices({"coop", "hold"});
  app.option("--preset", o.preset,
             "the coop planner's preset: 'default' (the smooth law, Newton steps to the\n"
             "loop's stationary point) or 'paper' (the paper's switched law and 500-step\n"
             "Euler loop)")
      .choices({"default", "paper"});
  app.option("--horizon-s", o.horizon_s, "planning horizon T_itr [s] (default: the paper's 5)")
      .range(1e-3, 1000);
  app.option("--log", o.log_file, "one CSV line per cycle (see coop_robot.cpp)").file();
  app.option("--status", o.status_file,
             "JSON snapshot (state, mode, poses, cycle time), rewritten every --status-ms via a "
             "rename")
      .file();
  app.option("--status-ms", o.status_ms, "period of --status [ms] (default 100)").range(1, 1e6);
  if (const auto rc = app.parse(argc, argv)) return rc;
  const auto colon = hub.rfind(':');
  o.hub_host = hub.substr(0, colon);
  o.hub_port = static_cast<std::uint16_t>(std::strtol(hub.c_str() + colon + 1, nullptr, 10));
  if (app.given("--team")) {
    if (!(team[0] >= 2 && team[0] <= 8 && team[0] == std::floor(team[0]) && team[1] >= 0 &&
          team[1] < team[0] && team[1] == std::floor(team[1])))
      return app.fail("--team: expected 'N I' with N in 2..8 and I in 0..N-1");
    o.team_count = static_cast<int>(team[0]);
    o.team_index = static_cast<int>(team[1]);
  }
  if (app.given("--team-models")) {
    if (o.team_count == 0) return app.fail("--team-models: needs --team");
    std::size_t start = 0;
    while (start <= team_models.size()) {
      const std::size_t comma = std::min(team_models.find(',', start), team_models.size());
      o.team_models.push_back(team_models.substr(start, comma - start));
      start = comma + 1;
    }
    if (o.team_models.size() != static_cast<std::size_t>(o.team_count))
      return app.fail("--team-models: expected " + std::to_string(o.team_count) +
                      " comma-separated models (one per robot of --team)");
    for (const std::string& m : o.team_models) {
      if (m != coop::PandaModel::kName && m != coop::Iiwa14Model::kName)
        return app.fail("--team-models: '" + m + "' is not a model (panda, iiwa14)");
    }
    const std::string& mine = o.team_models[static_cast<std::size_t>(o.team_index)];
    if (!app.given("--model")) o.model = mine;
    if (o.model != mine)
      return app.fail("--team-models: robot " + std::to_string(o.team_index) + " is " + mine +
                      ", not " + o.model + " (--model)");
  }
  o.q0_given = app.given("--q0");
  return std::nullopt;
}

[[maybe_unused]] void printPose(std::FILE* f, const coop::wire::WirePose& w) {
  for (float v : w.p) std::fprintf(f, ",%.9g", static_cast<double>(v));
  for (float v : w.q) std::fprintf(f, ",%.9g", static_cast<double>(v));
}

/// The robot's state as the demo shows it: coordinated (this cycle's
/// agreement, averaged over the whole team), holding (the hub holds the team,
/// or no agreement for longer than the hold timeout), late, waiting or
/// planner_error.
const char* teamState(coop::node::CycleMode mode, std::uint8_t hub_flags) {
  using coop::node::CycleMode;
  const bool hub_ok = (hub_flags & coop::wire::agreement_flags::kOk) != 0;
  switch (mode) {
    case CycleMode::kAgreed:
      return hub_ok ? "coordinated" : "holding";
    case CycleMode::kLate:
      return hub_ok ? "late" : "holding";
    case CycleMode::kHolding:
      return "holding";
    case CycleMode::kWaiting:
      return "waiting";
    default:
      return "planner_error";
  }
}

/// Writes the status snapshot to path.tmp and renames it onto path (a reader
/// never sees a partial file). Errors are ignored: the status is advisory.
template <typename Report>
void writeStatus(const std::string& path, int id, const Report& r, double cycle_ms,
                 const long* counts) {
  char buf[1024];
  const auto p = coop::wire::toWirePose(r.w_T_obj_d0);
  const int n = std::snprintf(
      buf, sizeof buf,
      "{\"id\":%d,\"cycle\":%u,\"mode\":\"%s\",\"state\":\"%s\",\"hub_flags\":%u,"
      "\"round\":%u,\"has_pose\":%s,\"pose\":[%.6f,%.6f,%.6f],\"proposal\":[%.6f,%.6f,%.6f],"
      "\"cycle_ms\":%.3f,\"counts\":{\"agreed\":%ld,\"late\":%ld,\"holding\":%ld,"
      "\"waiting\":%ld,\"planner_error\":%ld}}\n",
      id, r.cycle, coop::node::toString(r.mode), teamState(r.mode, r.hub_flags), r.hub_flags,
      r.round, r.has_pose ? "true" : "false", static_cast<double>(r.w_T_obj_d_wire.p[0]),
      static_cast<double>(r.w_T_obj_d_wire.p[1]), static_cast<double>(r.w_T_obj_d_wire.p[2]),
      static_cast<double>(p.p[0]), static_cast<double>(p.p[1]), static_cast<double>(p.p[2]),
      cycle_ms, counts[0], counts[1], counts[2], counts[3], counts[4]);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof buf) return;
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (f == nullptr) return;
  const bool written =
      std::fwrite(buf, 1, static_cast<std::size_t>(n), f) == static_cast<std::size_t>(n);
  if (std::fclose(f) == 0 && written) (void)std::rename(tmp.c_str(), path.c_str());
}

template <typename Planner>
int runRobot(const Options& o, Planner& planner,
             const coop::linux_target::SodiumAuthenticator& auth,
             const coop::Transform<double>& w_T_goal, const typename Planner::Joints& q_start) {
  using Joints = typename Planner::Joints;
  coop::linux_target::UdpTransport transport;
  if (transport.open(o.hub_host.c_str(), o.hub_port) != coop::Status::kOk) {
    std::fprintf(stderr, "coop-robot: cannot open a UDP socket to %s:%u\n", o.hub_host.c_str(),
                 o.hub_port);
    return 1;
  }
  coop::linux_target::MonotonicClock clock;
  coop::node::NodeConfig nc;
  nc.robot_id = static_cast<std::uint8_t>(o.id);
  nc.robot_session = static_cast<std::uint32_t>(coop::linux_target::randomSessionId());
  nc.agreement_deadline_ns = static_cast<std::int64_t>(o.deadline_ms * 1e6);
  nc.hold_timeout_ns = static_cast<std::int64_t>(o.hold_ms * 1e6);
  coop::node::RobotNode<Planner> node(nc, auth, planner);

  std::FILE* log = nullptr;
  if (!o.log_file.empty()) {
    log = std::fopen(o.log_file.c_str(), "w");
    if (log == nullptr) {
      std::fprintf(stderr, "coop-robot: cannot write %s\n", o.log_file.c_str());
      return 1;
    }
    std::fprintf(
        log,
        "# robot=%d session=%u\n# cycle,mode,sent,hub_session,round,hub_flags,"
        "px,py,pz,qw,qx,qy,qz(applied),ppx,ppy,ppz,pqw,pqx,pqy,pqz(proposed),q_ref_finite\n",
        o.id, nc.robot_session);
  }
  std::fprintf(stderr,
               "coop-robot %d: session=%u hub=%s:%u local port %u model=%s planner=%s preset=%s\n",
               o.id, nc.robot_session, o.hub_host.c_str(), o.hub_port, transport.localPort(),
               o.model.c_str(), o.planner.c_str(), o.preset.c_str());

  Joints q = q_start;
  const auto period = static_cast<std::int64_t>(o.period_ms * 1e6);
  std::int64_t next = clock.nowNs();
  coop::node::CycleMode last_mode = coop::node::CycleMode::kWaiting;
  std::uint64_t last_session = 0;
  long counts[5] = {0, 0, 0, 0, 0};
  const auto status_period = static_cast<std::int64_t>(o.status_ms * 1e6);
  std::int64_t next_status = clock.nowNs();
  for (long k = 0; !g_stop.load() && (o.cycles == 0 || k < o.cycles); ++k) {
    Joints q_ref = q;
    const std::int64_t start = clock.nowNs();
    const auto r = node.runCycle(transport, clock, q, w_T_goal, q_ref);
    const bool finite = q_ref.allFinite();
    if (finite) q = q_ref;  // the kinematic stand-in: the reference becomes the next measurement
    ++counts[static_cast<int>(r.mode)];
    if (!o.status_file.empty()) {
      const std::int64_t done = clock.nowNs();
      if (done >= next_status) {
        writeStatus(o.status_file, o.id, r, static_cast<double>(done - start) * 1e-6, counts);
        next_status = done + status_period;
      }
    }
    if (r.mode != last_mode || (r.has_pose && r.hub_session != last_session)) {
      std::fprintf(stderr, "coop-robot %d: cycle %u %s (hub session %llu round %u flags 0x%02x)\n",
                   o.id, r.cycle, coop::node::toString(r.mode),
                   static_cast<unsigned long long>(r.hub_session), r.round, r.hub_flags);
      last_mode = r.mode;
      last_session = r.hub_session;
    }
    if (log != nullptr) {
      std::fprintf(log, "%u,%s,%d,%llu,%u,%u", r.cycle, coop::node::toString(r.mode),
                   r.proposal_sent ? 1 : 0, static_cast<unsigned long long>(r.hub_session), r.round,
                   r.hub_flags);
      printPose(log, r.w_T_obj_d_wire);
      printPose(log, coop::wire::toWirePose(r.w_T_obj_d0));
      std::fprintf(log, ",%d\n", finite ? 1 : 0);
      std::fflush(log);
    }
    // Phase lock on the hub's broadcast: every robot receives the agreement at
    // about the same time, so starting the next cycle one period after it
    // (less this cycle's own time to propose) makes the proposals of the team
    // arrive together, whatever phase each robot started with.
    if (r.mode == coop::node::CycleMode::kAgreed && r.proposal_sent)
      next = r.agreed_ns + period - (r.sent_ns - start);
    else
      next += period;
    const std::int64_t now = clock.nowNs();
    if (next < now) next = now;  // a slow cycle: no catch-up burst
    timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  const auto& d = node.drops();
  char drops[512];
  int len =
      std::snprintf(drops, sizeof drops, "drops=%llu", static_cast<unsigned long long>(d.total()));
  for (std::size_t i = 1; i < coop::wire::kDropReasonCount; ++i) {
    const auto reason = static_cast<coop::wire::DropReason>(i);
    if (d[reason] > 0 && len > 0 && static_cast<std::size_t>(len) < sizeof drops)
      len +=
          std::snprintf(drops + len, sizeof drops - static_cast<std::size_t>(len), " %s=%llu",
                        coop::wire::toString(reason), static_cast<unsigned long long>(d[reason]));
  }
  std::fprintf(stderr,
               "coop-robot %d: final cycles=%u agreed=%ld late=%ld holding=%ld waiting=%ld "
               "planner_error=%ld accepted=%llu %s\n",
               o.id, node.cycle(), counts[0], counts[1], counts[2], counts[3], counts[4],
               static_cast<unsigned long long>(node.accepted()), drops);
  if (log != nullptr) {
    std::fprintf(log, "# final %s\n", drops);
    std::fclose(log);
  }
  return 0;
}

/// Sets up this robot of arm Model (geometry, start, goal) and runs its planner.
template <typename Model>
int runModel(const Options& o, const coop::linux_target::SodiumAuthenticator& auth) {
  coop::linux_target::RobotGeometry g;
  g.w_T_b.R = coop::rotZ<double>(o.base[3]);
  g.w_T_b.p = coop::Vec3<double>(o.base[0], o.base[1], o.base[2]);
  g.ee_T_obj.p = coop::Vec3<double>(o.grasp[0], o.grasp[1], o.grasp[2]);
  static_assert(Model::kDof == 7, "--q0 takes seven joints");
  coop::JointVector<double, Model> q0;
  for (int i = 0; i < Model::kDof; ++i)
    q0(i) = o.q0_given ? o.q0[i] : Model::kQReady[static_cast<std::size_t>(i)];
  coop::KinematicsData<double, Model> data;
  coop::forwardKinematics(data, q0);
  coop::Transform<double> w_T_goal = g.w_T_b * coop::objectPose(data, g.ee_T_obj);
  if (o.team_count > 0) {
    // The paper's set-up, every robot at its own model's ready pose
    // (--team-models; by default all of this model).
    std::array<coop::Transform<double>, coop::kMaxRobots> b_T_ee{};
    for (int r = 0; r < o.team_count; ++r) {
      const auto k = static_cast<std::size_t>(r);
      if (o.team_models.empty()) {
        b_T_ee[k] = coop::readyTcp<double, Model>();
      } else if (!coop::linux_target::readyTcpOf(o.team_models[k], b_T_ee[k])) {
        return 2;
      }
    }
    std::array<coop::RobotSetup<double>, coop::kMaxRobots> team{};
    coop::paperTeamOfTcps(o.team_count, b_T_ee, team, w_T_goal);
    g.w_T_b = team[static_cast<std::size_t>(o.team_index)].w_T_b;
    g.ee_T_obj = team[static_cast<std::size_t>(o.team_index)].ee_T_obj;
  }
  w_T_goal.p += coop::Vec3<double>(o.goal_offset[0], o.goal_offset[1], o.goal_offset[2]);
  return coop::linux_target::withPlanner<Model>(
      o.planner, o.preset == "paper", g, o.horizon_s, o.period_ms / 1000.0,
      [&](auto& planner) { return runRobot(o, planner, auth, w_T_goal, q0); });
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const auto rc = parseArgs(argc, argv, o)) return *rc;
  coop::linux_target::Key key{};
  const auto kerr = coop::linux_target::loadKeyFile(o.key_file.c_str(), key);
  if (kerr != coop::linux_target::KeyFileError::kOk) {
    std::fprintf(stderr, "coop-robot: refusing to start: key file '%s': %s\n", o.key_file.c_str(),
                 coop::linux_target::describe(kerr));
    return 1;
  }
  const coop::linux_target::SodiumAuthenticator auth(key);
  key.fill(0);
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  return coop::linux_target::withModel(
      o.model, [&](auto model) { return runModel<decltype(model)>(o, auth); });
}
