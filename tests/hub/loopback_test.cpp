// Integration on loopback with real processes: coop-hub and 2 or 3 coop-robot
// nodes, directly and through an impairing / attacking relay, with the hub
// and a robot killed and restarted. Every test stops by itself within seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include <sys/stat.h>

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/planner/agreement.hpp"
#include "coop/planner/paper_setup.hpp"
#include "loopback_harness.hpp"

namespace coop::test {
namespace {

constexpr unsigned kOk = wire::agreement_flags::kOk;
constexpr unsigned kHolding = wire::agreement_flags::kHolding;
constexpr unsigned kFault = wire::agreement_flags::kFault;

/// Options of robot `index` of a team. The protocol tests use the hold
/// planner (the network is under test, not the planner); the clean team runs
/// use the paper's planner so that the object really moves.
/// `models`: with a team, every robot's arm model (--team-models; empty: all Pandas).
std::vector<std::string> robotArgs(int index, const char* planner = "hold", int team = 0,
                                   const std::vector<std::string>& models = {}) {
  static const char* kBases[] = {"0 0 0 0", "1.2 0 0 3.14159265", "0.6 -0.9 0 1.57079633"};
  std::vector<std::string> a{"--period-ms", "10", "--deadline-ms", "8",
                             "--hold-ms",   "60", "--planner",     planner};
  if (team > 0) {
    a.insert(a.end(), {"--team", std::to_string(team) + " " + std::to_string(index),
                       "--goal-offset", "0.05 0 0.05"});
    if (!models.empty()) {
      std::string list;
      for (const std::string& m : models) list += (list.empty() ? "" : ",") + m;
      a.insert(a.end(), {"--team-models", list});
    }
  } else {
    a.insert(a.end(), {"--base", kBases[index % 3]});
  }
  return a;
}

struct RunLogs {
  std::vector<RobotLog> robots;  ///< every run of every robot
  std::vector<HubRound> rounds;  ///< every agreement any hub run sent
};

const HubRound* findRound(const RunLogs& logs, std::uint64_t session, std::uint32_t round) {
  for (const HubRound& r : logs.rounds)
    if (r.session == session && r.round == round) return &r;
  return nullptr;
}

const RobotRow* findProposal(const RunLogs& logs, int id, std::uint32_t session,
                             std::uint32_t cycle) {
  for (const RobotLog& l : logs.robots) {
    if (l.id != id || l.session != session) continue;
    for (const RobotRow& r : l.rows)
      if (r.cycle == cycle) return &r;
  }
  return nullptr;
}

/// Nothing a robot applied came from anywhere but the hub's answer to that
/// very cycle of that very run of the robot (no replay, no forgery), and
/// nothing non-finite reached a reference.
void expectOnlyGenuineAgreementsApplied(const RunLogs& logs) {
  std::size_t agreed = 0;
  for (const RobotLog& l : logs.robots) {
    for (const RobotRow& r : l.rows) {
      ASSERT_TRUE(r.q_ref_finite) << "robot " << l.id << " cycle " << r.cycle;
      for (double v : r.applied) ASSERT_TRUE(std::isfinite(v));
      if (r.mode != "agreed") continue;
      ++agreed;
      const HubRound* h = findRound(logs, r.hub_session, r.round);
      ASSERT_NE(h, nullptr) << "robot " << l.id << " applied a round no hub sent: " << r.round;
      EXPECT_EQ(h->pose, r.applied) << "robot " << l.id << " round " << r.round;
      bool echoed = false;
      for (const HubEntry& e : h->entries)
        echoed = echoed || (e.id == l.id && e.session == l.session && e.cycle == r.cycle);
      EXPECT_TRUE(echoed) << "robot " << l.id << " applied round " << r.round << " in cycle "
                          << r.cycle << " although it answered another cycle";
    }
  }
  EXPECT_GT(agreed, 0u);
}

/// Every averaged round is the shared mean of the proposals it names.
std::size_t expectAveragedRoundsAreTheMean(const RunLogs& logs) {
  std::size_t checked = 0;
  for (const HubRound& h : logs.rounds) {
    if ((h.flags & kOk) == 0) continue;
    PoseSet<double, kMaxRobots> set;
    bool complete = true;
    for (const HubEntry& e : h.entries) {
      EXPECT_NE(e.flags & wire::entry_flags::kContributed, 0u);
      const RobotRow* p = findProposal(logs, e.id, e.session, e.cycle);
      if (p == nullptr) {  // its log line was cut by a SIGKILL
        complete = false;
        break;
      }
      wire::WirePose w;
      for (std::size_t i = 0; i < 3; ++i) w.p[i] = static_cast<float>(p->proposed[i]);
      for (std::size_t i = 0; i < 4; ++i) w.q[i] = static_cast<float>(p->proposed[3 + i]);
      (void)set.push(wire::fromWirePose<double>(w));
    }
    if (!complete) continue;
    Transform<double> mean;
    EXPECT_EQ(agreeOnObjectPose(set, mean), Status::kOk);
    const wire::WirePose m = wire::toWirePose(mean);
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(h.pose[i], m.p[i], 1e-6) << "round " << h.round;
    double dot = 0;
    for (std::size_t i = 0; i < 4; ++i) dot += h.pose[3 + i] * m.q[i];
    EXPECT_NEAR(std::fabs(dot), 1.0, 1e-6) << "round " << h.round;
    ++checked;
  }
  return checked;
}

/// While a robot had no fresh agreement, it planned under the pose it last applied.
void expectHoldingKeepsTheLastAgreedPose(const RobotLog& l) {
  const RobotRow* last = nullptr;
  for (const RobotRow& r : l.rows) {
    if (r.mode == "agreed") last = &r;
    if ((r.mode == "late" || r.mode == "holding") && last != nullptr) {
      EXPECT_EQ(r.applied, last->applied) << "robot " << l.id << " cycle " << r.cycle;
    }
    EXPECT_NE(r.mode, "planner_error");
  }
}

// Sanitizer builds plan ~50x slower than the robot timeout allows, so there
// the clean runs use the hold planner (the network is what they test); the
// Release build runs the paper's planner and checks the object moves.
#ifdef NDEBUG
constexpr long kCleanCycles = 150;
constexpr const char* kCleanPlanner = "coop";
#else
constexpr long kCleanCycles = 150;
constexpr const char* kCleanPlanner = "hold";
#endif

void runCleanTeam(int robots, const std::vector<std::string>& models = {}) {
  Workspace ws;
  std::string ids;
  for (int i = 0; i < robots; ++i) ids += (i ? "," : "") + std::to_string(i + 2);
  HubProcess hub(ws, "hub", ids);
  ASSERT_NE(hub.port(), 0) << hub.log();
  std::vector<std::unique_ptr<RobotProcess>> procs;
  for (int i = 0; i < robots; ++i)
    procs.push_back(std::make_unique<RobotProcess>(ws, "robot" + std::to_string(i + 2), i + 2,
                                                   hub.port(), kCleanCycles,
                                                   robotArgs(i, kCleanPlanner, robots, models)));
  for (auto& p : procs) EXPECT_EQ(p->wait(60000), 0) << p->log();
  hub.stop();
  RunLogs logs;
  for (int i = 0; i < robots; ++i)
    logs.robots.push_back(parseRobotLog(ws.path("robot" + std::to_string(i + 2) + ".csv")));
  logs.rounds = parseHubRounds(hub.roundsPath());
  expectOnlyGenuineAgreementsApplied(logs);
  EXPECT_GT(expectAveragedRoundsAreTheMean(logs), static_cast<std::size_t>(kCleanCycles * 2 / 5));
  // Every robot used the same agreements: the rounds each applied are the same set.
  std::vector<std::set<std::uint32_t>> used(static_cast<std::size_t>(robots));
  for (int i = 0; i < robots; ++i) {
    RobotLog& l = logs.robots[static_cast<std::size_t>(i)];
    EXPECT_TRUE(l.ended_cleanly);
    EXPECT_EQ(l.drops["drops"], l.drops["stale"]) << "only start-up stragglers may be dropped";
    for (const RobotRow& r : l.rows)
      if (r.mode == "agreed") used[static_cast<std::size_t>(i)].insert(r.round);
    EXPECT_GT(used[static_cast<std::size_t>(i)].size(), static_cast<std::size_t>(kCleanCycles / 2))
        << "robot " << l.id;
  }
  std::set<std::uint32_t> common = used[0];
  for (const auto& u : used) {
    std::set<std::uint32_t> both;
    std::set_intersection(common.begin(), common.end(), u.begin(), u.end(),
                          std::inserter(both, both.begin()));
    common = both;
  }
  // A robot the scheduler delays may miss a round the others applied; they never
  // apply different agreements for one round (checked above), and nearly all are shared.
  for (const auto& u : used) EXPECT_GE(common.size() * 10, u.size() * 8);
#ifdef NDEBUG
  // The paper's planner carried the object toward the goal (initial pose + (0.05, 0, 0.05)).
  std::array<RobotSetup<double>, kMaxRobots> setups{};
  std::array<Transform<double>, kMaxRobots> b_T_ee{};
  for (std::size_t r = 0; r < b_T_ee.size(); ++r) {
    const bool iiwa = r < models.size() && models[r] == Iiwa14Model::kName;
    b_T_ee[r] = iiwa ? readyTcp<double, Iiwa14Model>() : readyTcp<double, PandaModel>();
  }
  Transform<double> w_T_obj0;
  paperTeamOfTcps(robots, b_T_ee, setups, w_T_obj0);
  const Vec3<double> goal = w_T_obj0.p + Vec3<double>(0.05, 0.0, 0.05);
  const PoseText& last = logs.robots[0].rows.back().applied;
  EXPECT_LT((Vec3<double>(last[0], last[1], last[2]) - goal).norm(),
            0.75 * (w_T_obj0.p - goal).norm())
      << "the team did not move the object toward the goal";
#endif
  // The last agreement is the same at every robot.
  for (const RobotLog& l : logs.robots)
    EXPECT_EQ(l.rows.back().applied, logs.robots[0].rows.back().applied);
}

TEST(Loopback, HubRefusesToStartWithAGroupReadableKeyAndSaysWhy) {
  Workspace ws;
  ASSERT_EQ(::chmod(ws.key().c_str(), 0640), 0);
  const std::string cfg = ws.path("hub.conf");
  std::ofstream(cfg) << "listen_address = 127.0.0.1\nlisten_port = 0\nrobots = 2,3\nkey_file = "
                     << ws.key() << "\n";
  hub::ChildProcess hub({binary("coop-hub"), "--config", cfg}, ws.path("hub.log"));
  EXPECT_EQ(hub.waitFor(std::chrono::milliseconds(5000)), 1);
  const std::string log = readFile(ws.path("hub.log"));
  EXPECT_NE(log.find("refusing to start"), std::string::npos) << log;
  EXPECT_NE(log.find("group or others"), std::string::npos) << log;
  hub::ChildProcess robot({binary("coop-robot"), "--hub", "127.0.0.1:9", "--id", "2", "--key",
                           ws.key(), "--cycles", "1"},
                          ws.path("robot.log"));
  EXPECT_EQ(robot.waitFor(std::chrono::milliseconds(5000)), 1);
  EXPECT_NE(readFile(ws.path("robot.log")).find("refusing to start"), std::string::npos);
}

TEST(Loopback, HubAndTwoRobotsAgreeOnTheMean) { runCleanTeam(2); }

TEST(Loopback, HubAndThreeRobotsAgreeOnTheMean) { runCleanTeam(3); }

// A mixed team: the hub sees task-space poses only, whatever the arm.
TEST(Loopback, APandaAndAnIiwaAgreeOnTheMean) { runCleanTeam(2, {"panda", "iiwa14"}); }

TEST(Loopback, LossDuplicationAndReorderingNeverApplyAStaleAgreement) {
  Workspace ws;
  HubProcess hub(ws, "hub", "2,3", 0, 200);
  ASSERT_NE(hub.port(), 0) << hub.log();
  UdpRelay::Impairments imp;
  imp.loss = 0.2;
  imp.duplicate = 0.2;
  imp.reorder = 0.2;
  UdpRelay relay(hub.port(), imp, ws.keyBytes(), 7);
  RobotProcess r2(ws, "robot2", 2, relay.port(), 250, robotArgs(0));
  RobotProcess r3(ws, "robot3", 3, relay.port(), 250, robotArgs(1));
  EXPECT_EQ(r2.wait(30000), 0);
  EXPECT_EQ(r3.wait(30000), 0);
  relay.stop();
  hub.stop();
  RunLogs logs{{parseRobotLog(r2.csvPath()), parseRobotLog(r3.csvPath())},
               parseHubRounds(hub.roundsPath())};
  expectOnlyGenuineAgreementsApplied(logs);
  EXPECT_GT(expectAveragedRoundsAreTheMean(logs), 20u);
  unsigned long long dup_or_stale = 0;
  for (RobotLog& l : logs.robots) {
    expectHoldingKeepsTheLastAgreedPose(l);
    std::size_t agreed = 0;
    for (const RobotRow& r : l.rows) agreed += r.mode == "agreed" ? 1u : 0u;
    EXPECT_GT(agreed, 40u) << "robot " << l.id;
    EXPECT_LT(agreed, 240u) << "robot " << l.id << ": the relay did not lose anything";
    dup_or_stale += l.drops["duplicate"] + l.drops["stale"];
  }
  EXPECT_GT(dup_or_stale, 0u);
  const auto hub_final = parseCounters(hub.log().substr(hub.log().rfind("final")));
  EXPECT_GT(hub_final.at("duplicate") + hub_final.at("stale"), 0u) << hub.log();
}

TEST(Loopback, ReplayedForgedAndNonFiniteDatagramsAreDroppedAndCounted) {
  Workspace ws;
  HubProcess hub(ws, "hub", "2,3");
  ASSERT_NE(hub.port(), 0) << hub.log();
  UdpRelay::Impairments imp;
  imp.replay_every_ms = 15;
  imp.forge_every_ms = 25;
  imp.nan_every_ms = 35;
  UdpRelay relay(hub.port(), imp, ws.keyBytes(), 3);
  RobotProcess r2(ws, "robot2", 2, relay.port(), 200, robotArgs(0));
  RobotProcess r3(ws, "robot3", 3, relay.port(), 200, robotArgs(1));
  EXPECT_EQ(r2.wait(30000), 0);
  EXPECT_EQ(r3.wait(30000), 0);
  relay.stop();
  hub.stop();
  EXPECT_GT(relay.replayed(), 20u);
  EXPECT_GT(relay.forged(), 10u);
  EXPECT_GT(relay.nans(), 5u);
  RunLogs logs{{parseRobotLog(r2.csvPath()), parseRobotLog(r3.csvPath())},
               parseHubRounds(hub.roundsPath())};
  expectOnlyGenuineAgreementsApplied(logs);
  EXPECT_GT(expectAveragedRoundsAreTheMean(logs), 50u);
  for (RobotLog& l : logs.robots) {
    expectHoldingKeepsTheLastAgreedPose(l);
    EXPECT_GT(l.drops["tag"], 0u) << "robot " << l.id;
    EXPECT_GT(l.drops["stale"] + l.drops["duplicate"], 0u) << "robot " << l.id;
    EXPECT_GT(l.drops["non_finite"], 0u) << "robot " << l.id;
    for (const RobotRow& r : l.rows) EXPECT_NE(r.applied[0], 5.0) << "a forged pose was applied";
  }
  const std::string hl = hub.log();
  const auto hub_final = parseCounters(hl.substr(hl.rfind("final")));
  EXPECT_GT(hub_final.count("tag") ? hub_final.at("tag") : 0, 0u) << hl;
  EXPECT_GT((hub_final.count("stale") ? hub_final.at("stale") : 0) +
                (hub_final.count("duplicate") ? hub_final.at("duplicate") : 0),
            0u)
      << hl;
}

TEST(Loopback, TeamHoldsWhileTheHubIsDownAndResumesWithTheRestartedHub) {
  Workspace ws;
  auto hub1 = std::make_unique<HubProcess>(ws, "hub1", "2,3");
  ASSERT_NE(hub1->port(), 0) << hub1->log();
  const std::uint16_t port = hub1->port();
  // The relay also replays the first hub's datagrams once the second one runs.
  UdpRelay relay(port, UdpRelay::Impairments{}, ws.keyBytes(), 5);
  RobotProcess r2(ws, "robot2", 2, relay.port(), 0, robotArgs(0));
  RobotProcess r3(ws, "robot3", 3, relay.port(), 0, robotArgs(1));
  sleepMs(1200);
  hub1->kill9();
  sleepMs(600);
  HubProcess hub2(ws, "hub2", "2,3", port);
  ASSERT_EQ(hub2.port(), port) << hub2.log();
  UdpRelay::Impairments replay;
  replay.replay_every_ms = 10;
  relay.setImpairments(replay);
  sleepMs(1500);
  r2.kill9();
  r3.kill9();
  relay.stop();
  hub2.stop();
  RunLogs logs{{parseRobotLog(r2.csvPath()), parseRobotLog(r3.csvPath())},
               parseHubRounds(hub1->roundsPath())};
  const auto second = parseHubRounds(hub2.roundsPath());
  ASSERT_FALSE(second.empty());
  const std::uint64_t s1 = logs.rounds.front().session;
  const std::uint64_t s2 = second.front().session;
  ASSERT_NE(s1, s2);
  logs.rounds.insert(logs.rounds.end(), second.begin(), second.end());
  expectOnlyGenuineAgreementsApplied(logs);
  EXPECT_GT(expectAveragedRoundsAreTheMean(logs), 50u);
  for (const RobotLog& l : logs.robots) {
    expectHoldingKeepsTheLastAgreedPose(l);
    // Agreed with hub 1, then held (the outage), then agreed with hub 2, in this order.
    const auto& rows = l.rows;
    std::size_t last1 = 0, first2 = rows.size();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].mode != "agreed") continue;
      if (rows[i].hub_session == s1) last1 = i;
      if (rows[i].hub_session == s2 && first2 == rows.size()) first2 = i;
    }
    ASSERT_LT(first2, rows.size()) << "robot " << l.id << " never resumed with the new hub";
    ASSERT_LT(last1, first2) << "robot " << l.id << " applied the old hub after the new one";
    std::size_t held = 0;
    for (std::size_t i = last1 + 1; i < first2; ++i) {
      EXPECT_NE(rows[i].mode, "agreed");
      EXPECT_EQ(rows[i].hub_session, s1) << "the held pose is not the last agreed one";
      held += rows[i].mode == "holding" ? 1u : 0u;
    }
    EXPECT_GT(held, 10u) << "robot " << l.id << " did not report holding during the outage";
    std::size_t agreed2 = 0;
    for (std::size_t i = first2; i < rows.size(); ++i)
      agreed2 += (rows[i].mode == "agreed" && rows[i].hub_session == s2) ? 1u : 0u;
    EXPECT_GT(agreed2, 30u) << "robot " << l.id;
  }
  EXPECT_GT(relay.replayed(), 50u);
}

TEST(Loopback, OneRobotKilledMakesTheTeamHoldUntilItIsBack) {
  Workspace ws;
  HubProcess hub(ws, "hub", "2,3", 0, 100);
  ASSERT_NE(hub.port(), 0) << hub.log();
  RobotProcess r2(ws, "robot2", 2, hub.port(), 0, robotArgs(0));
  auto r3 = std::make_unique<RobotProcess>(ws, "robot3a", 3, hub.port(), 0, robotArgs(1));
  sleepMs(1000);
  r3->kill9();
  sleepMs(700);
  RobotProcess r3b(ws, "robot3b", 3, hub.port(), 0, robotArgs(1));
  sleepMs(1200);
  r2.kill9();
  r3b.kill9();
  hub.stop();
  RunLogs logs{
      {parseRobotLog(r2.csvPath()), parseRobotLog(r3->csvPath()), parseRobotLog(r3b.csvPath())},
      parseHubRounds(hub.roundsPath())};
  ASSERT_NE(logs.robots[1].session, logs.robots[2].session);
  expectOnlyGenuineAgreementsApplied(logs);
  EXPECT_GT(expectAveragedRoundsAreTheMean(logs), 50u);
  // The hub held: while robot 3's first run was bound but silent, every round
  // carried holding + fault and one pose, the last averaged one; averaging
  // resumed with robot 3's new run.
  const std::uint32_t s3a = logs.robots[1].session;
  const std::uint32_t s3b = logs.robots[2].session;
  const auto& rounds = logs.rounds;
  auto entry3 = [](const HubRound& r) -> const HubEntry* {
    for (const HubEntry& e : r.entries)
      if (e.id == 3) return &e;
    return nullptr;
  };
  std::size_t first = rounds.size(), last = 0;
  for (std::size_t i = 0; i < rounds.size(); ++i) {
    const HubEntry* e = entry3(rounds[i]);
    if (rounds[i].entries.size() > 1 && e != nullptr && e->session == s3a &&
        (e->flags & wire::entry_flags::kLive) == 0) {
      first = std::min(first, i);
      last = i;
    }
  }
  ASSERT_LT(first, rounds.size()) << "the hub never noticed robot 3 was gone";
  std::size_t ok_before = first;
  while (ok_before > 0 && (rounds[ok_before].flags & kOk) == 0) --ok_before;
  ASSERT_NE(rounds[ok_before].flags & kOk, 0u);
  const PoseText held = rounds[ok_before].pose;
  std::size_t holding_rounds = 0;
  for (std::size_t i = first; i <= last; ++i) {
    if (rounds[i].entries.size() <= 1) continue;  // a join reply
    EXPECT_EQ(rounds[i].flags & (kHolding | kFault), kHolding | kFault);
    EXPECT_EQ(rounds[i].pose, held);
    ++holding_rounds;
  }
  EXPECT_GT(holding_rounds, 15u);
  bool resumed = false;
  for (std::size_t i = last + 1; i < rounds.size(); ++i) {
    const HubEntry* e = entry3(rounds[i]);
    resumed = resumed || ((rounds[i].flags & kOk) != 0 && e != nullptr && e->session == s3b);
  }
  EXPECT_TRUE(resumed) << "averaging never resumed with the restarted robot";
  // Robot 2 planned under the held pose throughout.
  const RobotLog& l2 = logs.robots[0];
  expectHoldingKeepsTheLastAgreedPose(l2);
  std::size_t fault_cycles = 0;
  for (const RobotRow& r : l2.rows) {
    if (r.mode == "agreed" && r.round >= rounds[first].round && r.round <= rounds[last].round) {
      EXPECT_NE(r.hub_flags & kFault, 0u);
      EXPECT_EQ(r.applied, held);
      ++fault_cycles;
    }
  }
  EXPECT_GT(fault_cycles, 15u);
}

}  // namespace
}  // namespace coop::test
