// The laser in the hub, in one process: the SCIP emulator (TCP on loopback,
// real time) -> LaserFeed (client thread + extraction) -> HubCore, with two
// scripted robots speaking the real protocol and reporting the POIs of the
// paper's set-up at the ready pose. The emulator's scene holds the same two
// robots, so only the self-filter (from the proposals' POIs) keeps their
// bodies out of the obstacles (no background model here). Every wait is
// bounded.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "coop/hub/hub_core.hpp"
#include "coop/hub/laser_feed.hpp"
#include "coop/hub/udp_hub.hpp"
#include "coop/laser/scip_simulator.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "paper_bodies.hpp"

namespace coop::hub {
namespace {

using laser::Vec3d;

constexpr std::uint64_t kSession = 0x5566778899AABBCCull;

/// A scripted robot: proposes a pose with its POIs, accepts the agreements
/// that echo its current cycle.
struct ScriptedRobot {
  std::uint8_t id;
  std::uint32_t session;
  Endpoint address;
  std::vector<Vec3d> chain;  ///< base, elbow, wrist, gripper, object (world)
  std::uint32_t cycle = 0;
  std::uint64_t hub_session = 0;
  std::uint32_t round_seen = 0;

  std::vector<std::uint8_t> propose(const wire::Authenticator& auth, const wire::WirePose& pose,
                                    const Vec3d& poi_shift) {
    wire::Proposal p;
    p.robot_id = id;
    p.robot_session = session;
    p.cycle = ++cycle;
    p.hub_session = hub_session;
    p.round_seen = round_seen;
    p.flags = wire::proposal_flags::kLocalOk;
    p.w_T_obj_d0 = pose;
    for (std::size_t i = 0; i < 4; ++i) {  // object, gripper, wrist, elbow
      const Vec3d v = chain[4 - i] + poi_shift;
      p.w_poi[i] = {static_cast<float>(v.x()), static_cast<float>(v.y()),
                    static_cast<float>(v.z())};
    }
    std::vector<std::uint8_t> b(wire::kProposalBytes);
    std::size_t n = 0;
    EXPECT_EQ(wire::encodeProposal(p, auth, b.data(), b.size(), n), Status::kOk);
    return b;
  }
  bool receive(const wire::Authenticator& auth, const std::vector<Outgoing>& out,
               wire::Agreement& got) {
    bool any = false;
    for (const Outgoing& o : out) {
      if (o.to != address) continue;
      wire::Agreement a;
      if (wire::decodeAgreement(o.bytes.data(), o.bytes.size(), auth, a) != wire::DropReason::kNone)
        continue;
      const wire::AgreementEntry* e = a.entryFor(id);
      if (e == nullptr || e->robot_session != session || e->cycle != cycle) continue;
      hub_session = a.hub_session;
      round_seen = a.round;
      got = a;
      any = true;
    }
    return any;
  }
};

laser::Stick stickAt(double x, double z) {
  laser::Stick s;
  s.from = s.to = Vec3d(x, 0.0, z);
  return s;
}

/// The paper's scene without walls (no background model runs, so walls would
/// only add clutter), the robots from the real kinematics, the given sticks.
laser::Scene sceneWith(const std::vector<laser::Stick>& sticks) {
  laser::Scene s = laser::Scene::paperDefault();
  s.walls.clear();
  s.robots = test::paperBodies();
  s.sticks = sticks;
  return s;
}

class LaserHubTest : public ::testing::Test {
 protected:
  void start(const laser::Scene& scene, laser::SimOptions options = {}) {
    sim = std::make_unique<laser::ScipSimulator>(scene, options);
    sim->listenTcp("127.0.0.1", 0);
    config.robots = {1, 2};
    config.key_file = "unused";
    config.robot_timeout_ns = 300'000'000;
    config.laser.sensor = "tcp:127.0.0.1:" + std::to_string(sim->port());
    config.laser.background_scans = 0;
    config.laser.stale_timeout_s = 0.3;
    config.robot_bases = {RobotBase{1, {0.0, 0.0, 0.0}}, RobotBase{2, {0.956, 0.0, 0.0}}};
    config.hold_when_obstacles_stale = true;
    hub = std::make_unique<HubCore>(config, auth, kSession);
    feed = std::make_unique<LaserFeed>(config.laser, config.robot_bases);
    feed->start();
    std::array<RobotSetup<double>, kMaxRobots> team{};
    paperTeam<double>(2, team, w_T_obj);
    const auto bodies = test::paperBodies();
    robots = {ScriptedRobot{1, 101u, Endpoint{0x7F000001u, 41001}, bodies[0].pois},
              ScriptedRobot{2, 102u, Endpoint{0x7F000001u, 41002}, bodies[1].pois}};
  }
  void TearDown() override {
    if (feed) feed->stop();
    if (sim) sim->stop();
  }

  /// One team cycle: the feed takes the newest scan, both robots propose
  /// (object pose moved by dx along x). True when robot 1 got its agreement.
  bool cycle(wire::Agreement& got, float dx = 0.0f) {
    feed->update(*hub, {}, laser::LaserClient::steadySecondsNow());
    std::vector<Outgoing> out;
    Transform<double> T = w_T_obj;
    T.p.x() += dx;
    const wire::WirePose pose = wire::toWirePose(T);
    for (ScriptedRobot& r : robots) {
      const auto b = r.propose(auth, pose, poi_shift);
      hub->onDatagram(b.data(), b.size(), r.address, monotonicNs(), out);
    }
    wire::Agreement other;
    const bool got2 = robots[1].receive(auth, out, other);
    return robots[0].receive(auth, out, got) && got2;
  }

  /// Cycles every 10 ms until pred(agreement) holds or timeout_s passes.
  template <typename Pred>
  bool cycleUntil(Pred pred, double timeout_s, wire::Agreement& a) {
    const double end = laser::LaserClient::steadySecondsNow() + timeout_s;
    while (laser::LaserClient::steadySecondsNow() < end) {
      if (cycle(a) && pred(a)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }

  static bool fresh(const wire::Agreement& a) {
    return (a.flags & wire::agreement_flags::kOk) != 0 &&
           (a.flags & wire::agreement_flags::kObstaclesStale) == 0;
  }
  /// Distance in the scan plane (x, z) between an obstacle and a point.
  static double planeDistance(const wire::WireObstacle& o, const Vec3d& p) {
    return std::hypot(static_cast<double>(o.p[0]) - p.x(), static_cast<double>(o.p[2]) - p.z());
  }

  HubConfig config;
  linux_target::SodiumAuthenticator auth{linux_target::Key{}};
  std::unique_ptr<laser::ScipSimulator> sim;
  std::unique_ptr<HubCore> hub;
  std::unique_ptr<LaserFeed> feed;
  Transform<double> w_T_obj;
  std::vector<ScriptedRobot> robots;
  Vec3d poi_shift = Vec3d::Zero();
};

TEST_F(LaserHubTest, SticksReachEveryAgreementWithinOneCentimetreAndTheRobotsGiveNone) {
  const std::vector<Vec3d> truth{Vec3d(0.478, 0.0, 0.95), Vec3d(1.35, 0.0, 1.0)};
  start(sceneWith({stickAt(truth[0].x(), truth[0].z()), stickAt(truth[1].x(), truth[1].z())}));
  wire::Agreement a;
  ASSERT_TRUE(cycleUntil([](const wire::Agreement& x) { return fresh(x); }, 5.0, a))
      << "no fresh agreement; laser stale: " << feed->staleReason();
  // Before the laser was fresh the team held (stale); from now on every
  // agreement carries exactly the two sticks.
  EXPECT_GT(hub->stats().rounds_stale, 0u);
  double worst = 0.0;
  for (int k = 0; k < 60; ++k) {
    ASSERT_TRUE(cycle(a));
    ASSERT_TRUE(fresh(a)) << "flags " << static_cast<unsigned>(a.flags);
    ASSERT_EQ(a.obstacle_count, 2) << "the robots' bodies must not be obstacles";
    for (const Vec3d& t : truth) {
      double best = 1e9;
      for (std::size_t i = 0; i < a.obstacle_count; ++i) {
        EXPECT_EQ(a.obstacles[i].kind, ObstacleKind::kLine);
        EXPECT_NEAR(std::fabs(a.obstacles[i].dir[1]), 1.0f, 1e-6f);  // along the plane normal
        best = std::min(best, planeDistance(a.obstacles[i], t));
      }
      worst = std::max(worst, best);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_LT(worst, 0.01);
  std::printf("largest stick position error: %.2f mm\n", worst * 1e3);
}

TEST_F(LaserHubTest, WithoutTheRobotsPoisTheirBodiesWouldBeObstacles) {
  // The control of the test above: the same scene, but the robots report
  // their POIs 2 m away, so the self-filter removes nothing of them.
  start(sceneWith({stickAt(0.478, 0.95)}));
  poi_shift = Vec3d(0.0, 0.0, 2.0);
  wire::Agreement a;
  ASSERT_TRUE(cycleUntil([](const wire::Agreement& x) { return fresh(x); }, 5.0, a));
  std::size_t most = 0;
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(cycle(a));
    most = std::max<std::size_t>(most, a.obstacle_count);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GT(most, 1u);
}

TEST_F(LaserHubTest, AMovingStickIsTrackedUnderOneId) {
  laser::Stick s;
  s.from = Vec3d(0.15, 0.0, 0.95);
  s.to = Vec3d(0.80, 0.0, 0.95);
  s.period_s = 4.0;
  const laser::Scene scene = sceneWith({s});
  start(scene);
  wire::Agreement a;
  ASSERT_TRUE(cycleUntil([](const wire::Agreement& x) { return fresh(x) && x.obstacle_count == 1; },
                         5.0, a));
  const int id = feed->tracks().at(0).id;
  double x_min = 1e9, x_max = -1e9, worst = 0.0;
  const double end = laser::LaserClient::steadySecondsNow() + 2.5;
  while (laser::LaserClient::steadySecondsNow() < end) {
    ASSERT_TRUE(cycle(a));
    ASSERT_TRUE(fresh(a));
    ASSERT_EQ(a.obstacle_count, 1);
    ASSERT_EQ(feed->tracks().at(0).id, id) << "the track was lost and restarted";
    // The scan behind this agreement is at most ~one period old (25 ms) plus
    // the poll delay: compare with the truth over that window.
    const double t = sim->sceneTime();
    double best = 1e9;
    for (double lag = 0.0; lag <= 0.045; lag += 0.001)
      best = std::min(best, planeDistance(a.obstacles[0], s.positionAt(t - lag)));
    worst = std::max(worst, best);
    x_min = std::min(x_min, static_cast<double>(a.obstacles[0].p[0]));
    x_max = std::max(x_max, static_cast<double>(a.obstacles[0].p[0]));
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GT(x_max - x_min, 0.3);  // it really moved
  EXPECT_LT(worst, 0.02);
  std::printf("moving stick: x %.3f..%.3f m, largest error %.1f mm\n", x_min, x_max, worst * 1e3);
}

TEST_F(LaserHubTest, ASensorDisconnectFlagsStaleHoldsTheTeamAndRecovers) {
  laser::SimOptions options;
  options.faults.disconnect_every = 40;  // 1 s of scans, then the cable is pulled
  options.faults.down_s = 0.6;           // and the sensor refuses connections for 0.6 s
  start(sceneWith({stickAt(0.478, 0.95)}), options);
  wire::Agreement a;
  ASSERT_TRUE(cycleUntil([](const wire::Agreement& x) { return fresh(x); }, 5.0, a));
  // The robots keep proposing a moving pose; while stale the hub holds the last mean.
  enum Phase { kFresh, kStale, kBack } phase = kFresh;
  wire::WirePose last_fresh = a.w_T_obj_d;
  int stale_rounds = 0, back_rounds = 0;
  float dx = 0.0f;
  const double end = laser::LaserClient::steadySecondsNow() + 6.0;
  while (laser::LaserClient::steadySecondsNow() < end && back_rounds < 20) {
    dx += 1e-4f;
    if (!cycle(a, dx)) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      continue;
    }
    const bool stale = (a.flags & wire::agreement_flags::kObstaclesStale) != 0;
    if (stale) {
      EXPECT_NE(phase, kBack) << "stale again before the next planned disconnect";
      phase = kStale;
      ++stale_rounds;
      EXPECT_EQ(a.flags & wire::agreement_flags::kOk, 0);
      EXPECT_NE(a.flags & wire::agreement_flags::kHolding, 0);
      EXPECT_NE(a.flags & wire::agreement_flags::kFault, 0);
      EXPECT_EQ(a.w_T_obj_d.p, last_fresh.p) << "the team must hold the last agreed pose";
    } else {
      ASSERT_NE(a.flags & wire::agreement_flags::kOk, 0);
      if (phase == kStale) phase = kBack;
      if (phase == kBack) {
        ++back_rounds;
        EXPECT_GT(a.w_T_obj_d.p[0], last_fresh.p[0]) << "averaging again";
        ASSERT_EQ(a.obstacle_count, 1);
        EXPECT_LT(planeDistance(a.obstacles[0], Vec3d(0.478, 0.0, 0.95)), 0.01);
      }
      last_fresh = a.w_T_obj_d;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_GT(stale_rounds, 10);  // 0.6 s down plus reconnecting, at 100 rounds/s
  EXPECT_GE(back_rounds, 20);
  EXPECT_GE(feed->clientStats().connects, 2u);
  std::printf("stale rounds %d, rounds after recovery %d, connects %llu\n", stale_rounds,
              back_rounds, static_cast<unsigned long long>(feed->clientStats().connects));
}

}  // namespace
}  // namespace coop::hub
