// coop-hub-bench: round latency and CPU use of a real coop-hub process on
// loopback. N robot nodes (the real RobotNode over UDP, with a trivial
// planner) run in lock-step at a fixed rate; per round the latency is the time
// from the last proposal sent to the agreement received at every robot. The
// hub's CPU use is read from /proc/PID/stat over the measured window and from
// wait4's rusage over its whole life.
//
// usage: coop-hub-bench [--robots N]... [--rate HZ] [--seconds S] [--hub PATH]
#include <poll.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "coop/cli/cli.hpp"
#include "child_process.hpp"
#include "coop/hub/hub_error.hpp"
#include "coop/linux/key_file.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/linux/udp_transport.hpp"
#include "coop/node/robot_node.hpp"

namespace {

using coop::hub::ChildProcess;
using coop::hub::HubError;

/// Proposes the goal shifted per robot; follows by holding q (no arm here).
struct BenchPlanner {
  using Scalar = double;
  using Joints = Eigen::Matrix<double, 7, 1>;
  double offset = 0.0;
  coop::Status propose(const Joints&, const coop::Transform<double>& goal,
                       const coop::ObstacleSet<double, coop::kMaxObstacles>&,
                       coop::Transform<double>& out, std::array<coop::Vec3<double>, 4>& poi,
                       std::uint8_t& flags) {
    out = goal;
    out.p.x() += offset;
    for (auto& p : poi) p = out.p;
    flags = 0;
    return coop::Status::kOk;
  }
  coop::Status follow(const Joints& q, const coop::Transform<double>&,
                      const coop::ObstacleSet<double, coop::kMaxObstacles>&, Joints& q_ref) {
    q_ref = q;
    return coop::Status::kOk;
  }
};
using Node = coop::node::RobotNode<BenchPlanner>;

std::int64_t nowNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

double procCpuSeconds(pid_t pid, double* user = nullptr) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string s((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const auto close = s.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream in(s.substr(close + 2));
  std::string field;
  unsigned long long utime = 0, stime = 0;
  for (int i = 3; i <= 15 && in >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  const auto tck = static_cast<double>(sysconf(_SC_CLK_TCK));
  if (user != nullptr) *user = static_cast<double>(utime) / tck;
  return static_cast<double>(utime + stime) / tck;
}

struct Result {
  int robots = 0;
  std::size_t rounds = 0;
  std::size_t lost = 0;
  std::size_t mismatched = 0;
  double median_us = 0, p99_us = 0, max_us = 0;
  double cpu_window = 0;  // fraction of one core
  double cpu_user = 0;    //   of which in user space
  double cpu_life = 0;
};

Result runOnce(const std::string& hub_path, int robots, double rate_hz, double seconds) {
  char tmpl[] = "/tmp/coop_hub_bench_XXXXXX";
  if (::mkdtemp(tmpl) == nullptr) throw HubError("mkdtemp failed");
  const std::string dir = tmpl;
  const std::string key = dir + "/key";
  if (coop::linux_target::writeNewKeyFile(key.c_str()) != coop::linux_target::KeyFileError::kOk)
    throw HubError("cannot write key");
  std::string ids;
  for (int i = 1; i <= robots; ++i) ids += (i > 1 ? "," : "") + std::to_string(i);
  {
    std::ofstream cfg(dir + "/hub.conf");
    cfg << "listen_address = 127.0.0.1\nlisten_port = 0\nrobots = " << ids
        << "\nkey_file = key\nrobot_timeout_ms = 500\nstats_interval_s = 0\nport_file = port\n";
  }
  ChildProcess hub({hub_path, "--config", dir + "/hub.conf"}, dir + "/hub.log");
  const std::int64_t hub_start = nowNs();
  std::uint16_t port = 0;
  for (int i = 0; i < 500 && port == 0; ++i) {
    std::ifstream pf(dir + "/port");
    int p = 0;
    if (pf >> p)
      port = static_cast<std::uint16_t>(p);
    else
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (port == 0) throw HubError("coop-hub did not start (see " + dir + "/hub.log)");

  coop::linux_target::Key k{};
  (void)coop::linux_target::loadKeyFile(key.c_str(), k);
  coop::linux_target::SodiumAuthenticator auth(k);
  std::vector<BenchPlanner> planners(static_cast<std::size_t>(robots));
  std::vector<std::unique_ptr<coop::linux_target::UdpTransport>> links;
  std::vector<std::unique_ptr<Node>> nodes;
  for (int i = 0; i < robots; ++i) {
    planners[static_cast<std::size_t>(i)].offset = 0.01 * i;
    coop::node::NodeConfig nc;
    nc.robot_id = static_cast<std::uint8_t>(i + 1);
    nc.robot_session = static_cast<std::uint32_t>(coop::linux_target::randomSessionId());
    nodes.push_back(std::make_unique<Node>(nc, auth, planners[static_cast<std::size_t>(i)]));
    links.push_back(std::make_unique<coop::linux_target::UdpTransport>());
    if (links.back()->open("127.0.0.1", port) != coop::Status::kOk) throw HubError("socket");
  }
  std::vector<pollfd> fds;
  for (auto& l : links) fds.push_back(pollfd{l->fd(), POLLIN, 0});

  const BenchPlanner::Joints q = BenchPlanner::Joints::Zero();
  const auto goal = coop::Transform<double>::fromTranslation({0.5, 0.0, 0.4});
  std::array<std::uint8_t, coop::wire::kMaxDatagramBytes> buf{};
  const auto period = static_cast<std::int64_t>(1e9 / rate_hz);
  const std::int64_t wait_ns = std::min<std::int64_t>(period, 5000000);

  std::vector<double> lat_us;
  Result res;
  res.robots = robots;
  auto round = [&](bool measure) {
    std::vector<coop::node::CycleReport<double>> reports(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      std::size_t n = 0;
      reports[i] = nodes[i]->beginCycle(q, goal, buf.data(), buf.size(), n);
      (void)links[i]->send(buf.data(), n);
    }
    const std::int64_t t0 = nowNs();
    std::int64_t t_last = t0;
    std::size_t agreed = 0;
    while (agreed < nodes.size()) {
      const std::int64_t left = t0 + wait_ns - nowNs();
      if (left <= 0) break;
      timespec ts{0, static_cast<long>(left)};
      if (::ppoll(fds.data(), fds.size(), &ts, nullptr) <= 0) continue;
      const std::int64_t t = nowNs();
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        if ((fds[i].revents & POLLIN) == 0) continue;
        const std::size_t got = links[i]->receive(buf.data(), buf.size(), 0);
        if (got == 0 || nodes[i]->agreedThisCycle()) continue;
        (void)nodes[i]->onDatagram(buf.data(), got, t);
        if (nodes[i]->agreedThisCycle()) {
          ++agreed;
          t_last = t;
        }
      }
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      BenchPlanner::Joints q_ref;
      nodes[i]->finishCycle(q, nowNs(), q_ref, reports[i]);
    }
    if (!measure) return agreed == nodes.size();
    ++res.rounds;
    if (agreed < nodes.size()) {
      ++res.lost;
      return false;
    }
    for (const auto& r : reports)
      if (r.round != reports[0].round || r.w_T_obj_d_wire.p != reports[0].w_T_obj_d_wire.p)
        ++res.mismatched;
    lat_us.push_back(static_cast<double>(t_last - t0) * 1e-3);
    return true;
  };

  // Warm-up: join, then a second of rounds.
  std::int64_t next = nowNs();
  for (int i = 0; i < static_cast<int>(rate_hz); ++i) {
    (void)round(false);
    next += period;
    timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  double user0 = 0, user1 = 0;
  const double cpu0 = procCpuSeconds(hub.pid(), &user0);
  const std::int64_t w0 = nowNs();
  const auto rounds = static_cast<long>(seconds * rate_hz);
  next = nowNs();
  for (long i = 0; i < rounds; ++i) {
    (void)round(true);
    next += period;
    timespec ts{static_cast<time_t>(next / 1000000000LL), static_cast<long>(next % 1000000000LL)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
  }
  const double wall = static_cast<double>(nowNs() - w0) * 1e-9;
  res.cpu_window = (procCpuSeconds(hub.pid(), &user1) - cpu0) / wall;
  res.cpu_user = (user1 - user0) / wall;
  hub.kill(SIGTERM);
  (void)hub.waitFor(std::chrono::milliseconds(3000));
  res.cpu_life = hub.cpuSeconds() / (static_cast<double>(nowNs() - hub_start) * 1e-9);

  std::sort(lat_us.begin(), lat_us.end());
  if (!lat_us.empty()) {
    res.median_us = lat_us[lat_us.size() / 2];
    res.p99_us = lat_us[std::min(lat_us.size() - 1, lat_us.size() * 99 / 100)];
    res.max_us = lat_us.back();
  }
  if (std::getenv("COOP_BENCH_VERBOSE") != nullptr) {
    std::ifstream hl(dir + "/hub.log");
    std::string line;
    while (std::getline(hl, line)) std::fprintf(stderr, "  hub: %s\n", line.c_str());
  }
  for (const char* f : {"/key", "/hub.conf", "/port", "/hub.log"}) ::unlink((dir + f).c_str());
  ::rmdir(dir.c_str());
  return res;
}

std::string defaultHubPath(const char* argv0) {
  std::string self = argv0;
  const auto slash = self.find_last_of('/');
  return (slash == std::string::npos ? std::string("./") : self.substr(0, slash + 1)) + "coop-hub";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> robot_counts;
  double rate = 1000.0;
  double seconds = 5.0;
  std::string hub_path = defaultHubPath(argv[0]);
  coop::cli::App app("coop-hub-bench",
                      "Round latency and CPU of coop-hub on loopback: spawns the hub and\n"
                      "simulated robots, one run per --robots value (default 2 and 8).");
  app.option("--robots", robot_counts, "team size, 2..8 (repeat for several runs)")
      .range(2, static_cast<double>(coop::kMaxRobots));
  app.option("--rate", rate, "rounds per second (default 1000)").range(1, 100000);
  app.option("--seconds", seconds, "length of each run [s] (default 5)").range(0.01, 86400);
  app.option("--hub", hub_path, "the coop-hub binary (default: next to this program)").file();
  if (const auto rc = app.parse(argc, argv)) return *rc;
  if (robot_counts.empty()) robot_counts = {2, 8};
  bool ok = true;
  std::printf("%-7s %-8s %-7s %-5s %-11s %-11s %-11s %-10s %-10s %-10s\n", "robots", "rate_hz",
              "rounds", "lost", "median_us", "p99_us", "max_us", "hub_cpu", "(user)",
              "hub_cpu_life");
  for (int n : robot_counts) {
    if (n < 2 || n > static_cast<int>(coop::kMaxRobots) || !(rate > 0) || !(seconds > 0)) {
      std::fprintf(stderr, "coop-hub-bench: robots in [2, %zu], rate and seconds > 0\n",
                   coop::kMaxRobots);
      return 2;
    }
    try {
      const Result r = runOnce(hub_path, n, rate, seconds);
      std::printf("%-7d %-8.0f %-7zu %-5zu %-11.1f %-11.1f %-11.1f %-9.2f%% %-9.2f%% %-9.2f%%\n",
                  r.robots, rate, r.rounds, r.lost, r.median_us, r.p99_us, r.max_us,
                  100.0 * r.cpu_window, 100.0 * r.cpu_user, 100.0 * r.cpu_life);
      if (r.mismatched > 0) {
        std::printf("  %zu robot agreements differed from their round's\n", r.mismatched);
        ok = false;
      }
      if (r.rounds == 0 || r.lost == r.rounds) ok = false;
    } catch (const HubError& e) {
      std::fprintf(stderr, "coop-hub-bench: %s\n", e.what());
      return 1;
    }
  }
  return ok ? 0 : 1;
}
