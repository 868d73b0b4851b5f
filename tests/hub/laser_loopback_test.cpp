// The laser end to end with real processes on loopback: coop-scip-sim (a
// scene with sticks at known positions and the paper's two robots) ->
// coop-hub (laser_* keys) -> two coop-robot nodes (--team, hold planner: the
// robots stand at the ready pose, so the emulator's bodies are where their
// POIs say). No background model, so only the self-filter keeps the robots'
// bodies out. The hub's round log (one line per agreement, obstacles in its
// last column) and the robots' CSV logs are checked. Bounded in time.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "loopback_harness.hpp"
#include "paper_bodies.hpp"

namespace coop::test {
namespace {

constexpr unsigned kOk = wire::agreement_flags::kOk;
constexpr unsigned kHolding = wire::agreement_flags::kHolding;
constexpr unsigned kFault = wire::agreement_flags::kFault;
constexpr unsigned kStale = wire::agreement_flags::kObstaclesStale;

struct Round {
  unsigned flags = 0;
  std::array<double, 3> p{};
  std::vector<std::array<double, 3>> obstacles;  ///< line points [m]
};

/// The round log with its obstacle column (kind:x:y:z;...).
std::vector<Round> parseRounds(const std::string& path) {
  std::vector<Round> out;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (line.back() == ',') c.emplace_back();
    if (c.size() != 12) continue;  // a line cut at the end
    Round r;
    r.flags = static_cast<unsigned>(std::stoul(c[2]));
    for (std::size_t i = 0; i < 3; ++i) r.p[i] = std::stod(c[3 + i]);
    std::stringstream os(c[11]);
    std::string o;
    while (std::getline(os, o, ';')) {
      unsigned kind = 0;
      std::array<double, 3> q{};
      if (std::sscanf(o.c_str(), "%u:%lf:%lf:%lf", &kind, &q[0], &q[1], &q[2]) == 4 && kind == 1)
        r.obstacles.push_back(q);
    }
    out.push_back(r);
  }
  return out;
}

std::string jsonVec(const Vec3<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

/// Emulator, hub and two robots; the robots run `cycles` cycles of 10 ms.
class LaserTeam {
 public:
  LaserTeam(const Workspace& ws, const std::vector<Vec3<double>>& sticks,
            const std::vector<std::string>& sim_faults, long cycles)
      : ws_(ws) {
    // The scene: the robots from the real kinematics (what the nodes report), no walls.
    std::ofstream scene(ws.path("scene.json"));
    scene << "{\"walls\": [], \"sticks\": [";
    for (std::size_t i = 0; i < sticks.size(); ++i)
      scene << (i ? ", " : "") << "{\"at\": " << jsonVec(sticks[i]) << ", \"radius\": 0.015}";
    scene << "], \"robots\": [";
    const auto bodies = paperBodies();
    for (std::size_t r = 0; r < bodies.size(); ++r) {
      scene << (r ? ", " : "") << "[";
      for (std::size_t k = 0; k < bodies[r].pois.size(); ++k)
        scene << (k ? ", " : "") << jsonVec(bodies[r].pois[k]);
      scene << "]";
    }
    scene << "]}\n";
    scene.close();

    std::vector<std::string> sim_args{
        binary("coop-scip-sim"), "--listen",   "127.0.0.1:0", "--scene",
        ws.path("scene.json"),   "--duration", "30"};
    sim_args.insert(sim_args.end(), sim_faults.begin(), sim_faults.end());
    sim_ = std::make_unique<hub::ChildProcess>(sim_args, ws.path("sim.log"));
    int sim_port = 0;
    for (int i = 0; i < 500 && sim_port == 0; ++i) {
      const std::string log = readFile(ws.path("sim.log"));
      const auto at = log.find("serving SCIP 2.0 on 127.0.0.1:");
      if (at != std::string::npos) sim_port = std::atoi(log.c_str() + at + 30);
      if (sim_port == 0) sleepMs(10);
    }
    EXPECT_NE(sim_port, 0) << readFile(ws.path("sim.log"));

    std::ofstream(ws.path("hub.conf"))
        << "listen_address = 127.0.0.1\nlisten_port = 0\nrobots = 1, 2\nkey_file = " << ws.key()
        << "\nrobot_timeout_ms = 100\nstats_interval_s = 1\nport_file = " << ws.path("hub.port")
        << "\nround_log = " << ws.path("hub.rounds") << "\nstatus_file = " << ws.path("hub.json")
        << "\nlaser_sensor = tcp:127.0.0.1:" << sim_port
        << "\nlaser_background_scans = 0\nlaser_stale_timeout_ms = 300\n"
           "robot_base = 1 0 0 0\nrobot_base = 2 0.956 0 0\n";
    hub_ = std::make_unique<hub::ChildProcess>(
        std::vector<std::string>{binary("coop-hub"), "--config", ws.path("hub.conf")},
        ws.path("hub.log"));
    int port = 0;
    for (int i = 0; i < 500 && port == 0; ++i) {
      std::ifstream pf(ws.path("hub.port"));
      if (!(pf >> port)) sleepMs(10);
    }
    EXPECT_NE(port, 0) << readFile(ws.path("hub.log"));
    for (int i = 0; i < 2; ++i) {
      robots_.push_back(std::make_unique<RobotProcess>(
          ws, "robot" + std::to_string(i + 1), i + 1, static_cast<std::uint16_t>(port), cycles,
          std::vector<std::string>{"--team", "2 " + std::to_string(i), "--planner", "hold",
                                   "--period-ms", "10", "--deadline-ms", "8", "--hold-ms", "60"}));
    }
  }
  /// Waits for the robots, then stops the hub and the emulator.
  void finish(int timeout_ms) {
    for (auto& r : robots_) EXPECT_EQ(r->wait(timeout_ms), 0);
    hub_->kill(SIGTERM);
    EXPECT_EQ(hub_->waitFor(std::chrono::milliseconds(3000)), 0);
    sim_->kill(SIGTERM);
    (void)sim_->waitFor(std::chrono::milliseconds(3000));
  }
  std::vector<Round> rounds() const { return parseRounds(ws_.path("hub.rounds")); }
  RobotLog robotLog(int i) const {
    return parseRobotLog(robots_[static_cast<std::size_t>(i)]->csvPath());
  }
  std::string hubLog() const { return readFile(ws_.path("hub.log")); }

 private:
  const Workspace& ws_;
  std::unique_ptr<hub::ChildProcess> sim_, hub_;
  std::vector<std::unique_ptr<RobotProcess>> robots_;
};

double planeDistance(const std::array<double, 3>& o, const Vec3<double>& t) {
  return std::hypot(o[0] - t.x(), o[2] - t.z());
}

TEST(HubLaserLoopback, TheHubSendsTheSticksWithinOneCentimetreAndNotTheRobots) {
  Workspace ws;
  const std::vector<Vec3<double>> sticks{{0.478, 0.0, 0.95}, {1.35, 0.0, 1.0}};
  LaserTeam team(ws, sticks, {}, 250);
  team.finish(15000);
  const std::vector<Round> rounds = team.rounds();
  ASSERT_FALSE(rounds.empty()) << team.hubLog();
  // The first rounds hold (the laser is not yet fresh); from the first fresh
  // one on, every round is averaged and carries exactly the two sticks.
  std::size_t first_ok = 0;
  while (first_ok < rounds.size() && (rounds[first_ok].flags & kOk) == 0) {
    EXPECT_NE(rounds[first_ok].flags & kStale, 0u);
    ++first_ok;
  }
  ASSERT_LT(first_ok, rounds.size()) << team.hubLog();
  double worst = 0.0;
  std::size_t ok = 0;
  for (std::size_t i = first_ok; i < rounds.size(); ++i) {
    const Round& r = rounds[i];
    // (At the very end the robots stop one after the other: the hub then holds
    // for the silent one, flags holding and fault, but never stale.)
    ASSERT_EQ(r.flags & kStale, 0u) << "round " << i;
    ok += (r.flags & kOk) != 0 ? 1u : 0u;
    ASSERT_EQ(r.obstacles.size(), 2u) << "round " << i << ": the robots must give no obstacle";
    for (const auto& t : sticks) {
      const double d = std::min(planeDistance(r.obstacles[0], t), planeDistance(r.obstacles[1], t));
      worst = std::max(worst, d);
    }
  }
  EXPECT_GT(ok, 100u);
  EXPECT_LT(worst, 0.01);
  std::printf("%zu fresh rounds, largest stick error %.2f mm\n", ok, worst * 1e3);
  // The robots applied agreements carrying the obstacles (mode agreed, flags ok).
  for (int i = 0; i < 2; ++i) {
    std::size_t applied = 0;
    for (const RobotRow& row : team.robotLog(i).rows)
      applied += row.mode == "agreed" && (row.hub_flags & kOk) != 0 ? 1u : 0u;
    EXPECT_GT(applied, 100u) << "robot " << i + 1;
  }
}

TEST(HubLaserLoopback, ASensorDisconnectHoldsTheTeamAndItResumes) {
  Workspace ws;
  // 1.5 s of scans, then the connection drops and the sensor is away 0.7 s.
  LaserTeam team(ws, {{0.478, 0.0, 0.95}}, {"--disconnect-every", "60", "--down-ms", "700"}, 400);
  team.finish(20000);
  const std::vector<Round> rounds = team.rounds();
  // Every stale round holds (holding, fault, never the mean) ...
  for (std::size_t k = 0; k < rounds.size(); ++k)
    if ((rounds[k].flags & kStale) != 0) {
      ASSERT_EQ(rounds[k].flags & (kOk | kHolding | kFault), kHolding | kFault) << "round " << k;
    }
  // ... and the run goes ok -> stale -> ok again with the stick back. (A
  // robot that misses its timeout on a loaded machine makes the hub hold
  // for it too, flags holding and fault without stale: allowed anywhere.)
  std::size_t i = 0;
  while (i < rounds.size() && (rounds[i].flags & kOk) == 0) ++i;
  ASSERT_LT(i, rounds.size()) << "never ok\n" << team.hubLog();
  while (i < rounds.size() && (rounds[i].flags & kStale) == 0) ++i;
  ASSERT_LT(i, rounds.size()) << "no stale phase\n" << team.hubLog();
  std::size_t stale = 0;
  for (; i < rounds.size() && (rounds[i].flags & kOk) == 0; ++i)
    stale += (rounds[i].flags & kStale) != 0 ? 1u : 0u;
  EXPECT_GT(stale, 20u);  // 0.7 s down at 100 rounds/s, plus the stale timeout
  std::size_t back = 0;
  for (; i < rounds.size() && (rounds[i].flags & kStale) == 0; ++i) {
    if ((rounds[i].flags & kOk) == 0) continue;
    ++back;
    ASSERT_EQ(rounds[i].obstacles.size(), 1u);
    EXPECT_LT(planeDistance(rounds[i].obstacles[0], {0.478, 0.0, 0.95}), 0.01);
  }
  EXPECT_GT(back, 20u) << "the team did not resume\n" << team.hubLog();
  std::printf("stale (held) rounds %zu, then %zu ok rounds\n", stale, back);
  // Each robot saw it: agreements flagged holding + stale were applied, and
  // ok ones after them.
  for (int r = 0; r < 2; ++r) {
    bool held = false, resumed = false;
    for (const RobotRow& row : team.robotLog(r).rows) {
      if (row.mode == "agreed" && (row.hub_flags & (kHolding | kStale)) == (kHolding | kStale))
        held = true;
      if (held && row.mode == "agreed" && (row.hub_flags & kOk) != 0) resumed = true;
    }
    EXPECT_TRUE(held) << "robot " << r + 1;
    EXPECT_TRUE(resumed) << "robot " << r + 1;
  }
  EXPECT_NE(team.hubLog().find("obstacles stale"), std::string::npos);
}

}  // namespace
}  // namespace coop::test
