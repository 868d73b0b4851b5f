// coop-robot: one robot node over UDP against a kinematic stand-in of the arm
// (the joint reference of each cycle is the next measured q). For demos and
// the loopback integration tests; the MuJoCo simulator drives the same node.
//
// usage: coop-robot --hub HOST:PORT --id N --key FILE [options]   (see --help)
#include <getopt.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>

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
  double horizon_s = 0.0;             // --horizon-s: planning horizon T_itr (0: the paper's 5 s)
  int team_count = 0;                 // --team: the paper's set-up for this many robots
  int team_index = 0;                 //   and this robot's place in it
  double base[4] = {0, 0, 0, 0};      // w_T_b: x y z [m], yaw [rad]
  double grasp[3] = {0, 0, 0};        // ee_T_obj translation [m]
  double goal_offset[3] = {0, 0, 0};  // goal = initial object pose + offset [m]
  double q0[7] = {0.0, -0.785398163, 0.0, -2.35619449, 0.0, 1.57079633, 0.785398163};
};

void usage(std::FILE* f) {
  std::fputs(
      "usage: coop-robot --hub HOST:PORT --id N --key FILE [options]\n"
      "  --cycles N          stop after N cycles (default: run until SIGINT/SIGTERM)\n"
      "  --period-ms P       cycle period [ms] (default 10)\n"
      "  --deadline-ms D     wait for the cycle's agreement at most D ms (default 5)\n"
      "  --hold-ms H         report holding after H ms without agreement (default 50)\n"
      "  --team 'N I'        the paper's set-up for N robots (2: Section 5.1; more: on a\n"
      "                      circle), this robot at index I (0-based): sets base and grasp\n"
      "  --base 'X Y Z YAW'  robot base in the world [m, rad] (default 0 0 0 0)\n"
      "  --grasp 'X Y Z'     object origin in the TCP frame [m] (default 0 0 0)\n"
      "  --goal-offset 'X Y Z'  goal = initial object pose moved by this [m]\n"
      "  --q0 'Q1 ... Q7'    initial joints [rad] (default: the ready pose)\n"
      "  --planner NAME      " COOP_ROBOT_PLANNER_HELP
      "\n"
      "  --horizon-s T       planning horizon T_itr [s] (default: the paper's 5)\n"
      "  --log FILE          one CSV line per cycle (see coop_robot.cpp)\n"
      "  --status FILE       JSON snapshot (state, mode, poses, cycle time), rewritten\n"
      "                      every --status-ms (default 100) via a rename\n",
      f);
}

bool parseNumbers(const char* text, double* out, int n) {
  char* end = nullptr;
  const char* p = text;
  for (int i = 0; i < n; ++i) {
    out[i] = std::strtod(p, &end);
    if (end == p || !std::isfinite(out[i])) return false;
    p = end;
  }
  while (*p == ' ') ++p;
  return *p == '\0';
}

bool parseArgs(int argc, char** argv, Options& o) {
  enum {
    kCycles = 1000,
    kPeriod,
    kDeadline,
    kHold,
    kBase,
    kGrasp,
    kGoal,
    kQ0,
    kPlanner,
    kLog,
    kTeam,
    kHorizon,
    kStatus,
    kStatusMs
  };
  static const option kOptions[] = {{"hub", required_argument, nullptr, 'H'},
                                    {"id", required_argument, nullptr, 'i'},
                                    {"key", required_argument, nullptr, 'k'},
                                    {"cycles", required_argument, nullptr, kCycles},
                                    {"period-ms", required_argument, nullptr, kPeriod},
                                    {"deadline-ms", required_argument, nullptr, kDeadline},
                                    {"hold-ms", required_argument, nullptr, kHold},
                                    {"base", required_argument, nullptr, kBase},
                                    {"grasp", required_argument, nullptr, kGrasp},
                                    {"goal-offset", required_argument, nullptr, kGoal},
                                    {"q0", required_argument, nullptr, kQ0},
                                    {"team", required_argument, nullptr, kTeam},
                                    {"horizon-s", required_argument, nullptr, kHorizon},
                                    {"planner", required_argument, nullptr, kPlanner},
                                    {"log", required_argument, nullptr, kLog},
                                    {"status", required_argument, nullptr, kStatus},
                                    {"status-ms", required_argument, nullptr, kStatusMs},
                                    {"help", no_argument, nullptr, 'h'},
                                    {nullptr, 0, nullptr, 0}};
  int c = 0;
  bool ok = true;
  while ((c = getopt_long(argc, argv, "H:i:k:h", kOptions, nullptr)) != -1) {
    switch (c) {
      case 'H': {
        const char* colon = std::strrchr(optarg, ':');
        if (colon == nullptr) return false;
        o.hub_host.assign(optarg, static_cast<std::size_t>(colon - optarg));
        o.hub_port = static_cast<std::uint16_t>(std::atoi(colon + 1));
        break;
      }
      case 'i':
        o.id = std::atoi(optarg);
        break;
      case 'k':
        o.key_file = optarg;
        break;
      case kCycles:
        o.cycles = std::atol(optarg);
        break;
      case kPeriod:
        ok = parseNumbers(optarg, &o.period_ms, 1) && ok;
        break;
      case kDeadline:
        ok = parseNumbers(optarg, &o.deadline_ms, 1) && ok;
        break;
      case kHold:
        ok = parseNumbers(optarg, &o.hold_ms, 1) && ok;
        break;
      case kBase:
        ok = parseNumbers(optarg, o.base, 4) && ok;
        break;
      case kGrasp:
        ok = parseNumbers(optarg, o.grasp, 3) && ok;
        break;
      case kGoal:
        ok = parseNumbers(optarg, o.goal_offset, 3) && ok;
        break;
      case kQ0:
        ok = parseNumbers(optarg, o.q0, 7) && ok;
        break;
      case kPlanner:
        o.planner = optarg;
        break;
      case kHorizon:
        ok = parseNumbers(optarg, &o.horizon_s, 1) && o.horizon_s > 0 && ok;
        break;
      case kTeam: {
        double t[2] = {0, 0};
        ok = parseNumbers(optarg, t, 2) && t[0] >= 2 && t[0] <= 8 && t[1] >= 0 && t[1] < t[0] && ok;
        o.team_count = static_cast<int>(t[0]);
        o.team_index = static_cast<int>(t[1]);
        break;
      }
      case kLog:
        o.log_file = optarg;
        break;
      case kStatus:
        o.status_file = optarg;
        break;
      case kStatusMs:
        ok = parseNumbers(optarg, &o.status_ms, 1) && o.status_ms > 0 && ok;
        break;
      case 'h':
        usage(stdout);
        std::exit(0);
      default:
        return false;
    }
  }
  return ok && optind == argc && o.hub_port != 0 && o.id >= 1 && o.id <= 255 &&
         !o.key_file.empty() && o.period_ms > 0 && o.deadline_ms > 0 && o.hold_ms > 0;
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
  std::fprintf(stderr, "coop-robot %d: session=%u hub=%s:%u local port %u planner=%s\n", o.id,
               nc.robot_session, o.hub_host.c_str(), o.hub_port, transport.localPort(),
               o.planner.c_str());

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

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!parseArgs(argc, argv, o)) {
    usage(stderr);
    return 2;
  }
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

  coop::linux_target::RobotGeometry g;
  g.w_T_b.R = coop::rotZ<double>(o.base[3]);
  g.w_T_b.p = coop::Vec3<double>(o.base[0], o.base[1], o.base[2]);
  g.ee_T_obj.p = coop::Vec3<double>(o.grasp[0], o.grasp[1], o.grasp[2]);
  coop::JointVector<double> q0;
  for (int i = 0; i < 7; ++i) q0(i) = o.q0[i];
  coop::KinematicsData<double> data;
  coop::forwardKinematics(data, q0);
  coop::Transform<double> w_T_goal = g.w_T_b * coop::objectPose(data, g.ee_T_obj);
  if (o.team_count > 0) {
    std::array<coop::RobotSetup<double>, coop::kMaxRobots> team{};
    coop::paperTeam<double>(o.team_count, team, w_T_goal);
    g.w_T_b = team[static_cast<std::size_t>(o.team_index)].w_T_b;
    g.ee_T_obj = team[static_cast<std::size_t>(o.team_index)].ee_T_obj;
  }
  w_T_goal.p += coop::Vec3<double>(o.goal_offset[0], o.goal_offset[1], o.goal_offset[2]);
  return coop::linux_target::withPlanner(o.planner, g, o.horizon_s, [&](auto& planner) {
    return runRobot(o, planner, auth, w_T_goal, q0);
  });
}
