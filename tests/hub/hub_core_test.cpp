#include "coop/hub/hub_core.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "coop/hub/hub_error.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/planner/agreement.hpp"

namespace coop::hub {
namespace {

constexpr std::uint64_t kSession = 0x1122334455667788ull;
constexpr std::int64_t kMs = 1000000;

linux_target::Key keyOf(std::uint8_t seed) {
  linux_target::Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(seed + 3 * i);
  return k;
}

wire::WirePose poseAt(float x, float yaw) {
  Transform<double> T;
  T.p = Vec3<double>(x, 0.1, 0.2);
  T.R = rotZ<double>(yaw);
  return wire::toWirePose(T);
}

/// A scripted robot speaking the real protocol to a HubCore.
struct FakeRobot {
  std::uint8_t id;
  std::uint32_t session;
  Endpoint address;
  std::uint32_t cycle = 0;
  std::uint64_t hub_session = 0;
  std::uint32_t round_seen = 0;

  std::vector<std::uint8_t> propose(const wire::Authenticator& auth, const wire::WirePose& pose) {
    wire::Proposal p;
    p.robot_id = id;
    p.robot_session = session;
    p.cycle = ++cycle;
    p.hub_session = hub_session;
    p.round_seen = round_seen;
    p.flags = wire::proposal_flags::kLocalOk;
    p.w_T_obj_d0 = pose;
    std::vector<std::uint8_t> b(wire::kProposalBytes);
    std::size_t n = 0;
    EXPECT_EQ(wire::encodeProposal(p, auth, b.data(), b.size(), n), Status::kOk);
    return b;
  }
  /// Accepts the agreements addressed to it that echo its current cycle.
  std::vector<wire::Agreement> receive(const wire::Authenticator& auth,
                                       const std::vector<Outgoing>& out) {
    std::vector<wire::Agreement> got;
    for (const Outgoing& o : out) {
      if (o.to != address) continue;
      wire::Agreement a;
      if (wire::decodeAgreement(o.bytes.data(), o.bytes.size(), auth, a) != wire::DropReason::kNone)
        continue;
      const wire::AgreementEntry* e = a.entryFor(static_cast<std::uint8_t>(id));
      if (e == nullptr || e->robot_session != session || e->cycle != cycle) continue;
      hub_session = a.hub_session;
      round_seen = a.round;
      got.push_back(a);
    }
    return got;
  }
};

class HubCoreTest : public ::testing::Test {
 protected:
  HubCoreTest() {
    config.robots = {2, 3};
    config.robot_timeout_ns = 50 * kMs;
    config.key_file = "unused";
  }
  /// Joins both robots (each learns the session from a join reply).
  void join(HubCore& hub, std::int64_t now) {
    for (FakeRobot* r : {&r2, &r3}) {
      std::vector<Outgoing> out;
      const auto b = r->propose(auth, poseAt(0, 0));
      hub.onDatagram(b.data(), b.size(), r->address, now, out);
      ASSERT_EQ(r->receive(auth, out).size(), 1u);
      ASSERT_EQ(r->hub_session, kSession);
    }
  }
  /// One cycle of both robots; returns what robot 2 received.
  std::vector<wire::Agreement> cycle(HubCore& hub, std::int64_t now, const wire::WirePose& p2,
                                     const wire::WirePose& p3,
                                     std::vector<wire::Agreement>* got3 = nullptr) {
    std::vector<Outgoing> out;
    const auto b2 = r2.propose(auth, p2);
    hub.onDatagram(b2.data(), b2.size(), r2.address, now, out);
    const auto b3 = r3.propose(auth, p3);
    hub.onDatagram(b3.data(), b3.size(), r3.address, now, out);
    auto a3 = r3.receive(auth, out);
    if (got3 != nullptr) *got3 = a3;
    return r2.receive(auth, out);
  }

  HubConfig config;
  linux_target::SodiumAuthenticator auth{keyOf(1)};
  FakeRobot r2{2, 1002u, Endpoint{0x7F000001u, 40002}};
  FakeRobot r3{3, 1003u, Endpoint{0x7F000001u, 40003}};
};

TEST_F(HubCoreTest, RefusesFewerThanTwoOrRepeatedRobots) {
  HubConfig one = config;
  one.robots = {2};
  EXPECT_THROW(HubCore(one, auth, kSession), HubError);
  HubConfig twice = config;
  twice.robots = {2, 2};
  EXPECT_THROW(HubCore(twice, auth, kSession), HubError);
  EXPECT_THROW(HubCore(config, auth, 0), HubError);
}

TEST_F(HubCoreTest, AProposalWithoutTheSessionGetsOnlyAJoinReply) {
  HubCore hub(config, auth, kSession);
  std::vector<Outgoing> out;
  const auto b = r2.propose(auth, poseAt(0, 0));
  hub.onDatagram(b.data(), b.size(), r2.address, 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].to, r2.address);
  const auto got = r2.receive(auth, out);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].entryFor(2)->flags & wire::entry_flags::kContributed, 0);
  EXPECT_EQ(got[0].flags & wire::agreement_flags::kHasPose, 0);
  EXPECT_EQ(hub.stats().rounds, 0u);
  EXPECT_EQ(hub.stats().proposals, 0u);
  EXPECT_EQ(hub.stats().join_replies, 1u);
}

TEST_F(HubCoreTest, AgreementIsTheSharedMeanOfTheLatestProposals) {
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  std::vector<wire::Agreement> got3;
  const wire::WirePose p2 = poseAt(0.4f, 0.3f);
  const wire::WirePose p3 = poseAt(0.6f, -0.1f);
  const auto got2 = cycle(hub, kMs, p2, p3, &got3);
  ASSERT_EQ(got2.size(), 1u);
  ASSERT_EQ(got3.size(), 1u);
  const wire::Agreement& a = got2[0];
  EXPECT_EQ(a.flags & wire::agreement_flags::kOk, wire::agreement_flags::kOk);
  EXPECT_NE(a.flags & wire::agreement_flags::kHasPose, 0);
  EXPECT_EQ(a.round, got3[0].round);
  EXPECT_EQ(a.w_T_obj_d.p, got3[0].w_T_obj_d.p);
  EXPECT_EQ(a.w_T_obj_d.q, got3[0].w_T_obj_d.q);
  PoseSet<double, kMaxRobots> set;
  (void)set.push(wire::fromWirePose<double>(p2));
  (void)set.push(wire::fromWirePose<double>(p3));
  Transform<double> mean;
  ASSERT_EQ(agreeOnObjectPose(set, mean), Status::kOk);
  const wire::WirePose expect = wire::toWirePose(mean);
  EXPECT_EQ(a.w_T_obj_d.p, expect.p);
  EXPECT_EQ(a.w_T_obj_d.q, expect.q);
  EXPECT_NEAR(a.w_T_obj_d.p[0], 0.5f, 1e-6f);
  for (int id : {2, 3}) {
    ASSERT_NE(a.entryFor(static_cast<std::uint8_t>(id)), nullptr);
    EXPECT_EQ(a.entryFor(static_cast<std::uint8_t>(id))->flags,
              wire::entry_flags::kContributed | wire::entry_flags::kLive);
  }
}

TEST_F(HubCoreTest, WaitsForEveryLiveRobotBeforeARound) {
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  (void)cycle(hub, kMs, poseAt(0, 0), poseAt(0, 0));
  std::vector<Outgoing> out;
  const auto b = r2.propose(auth, poseAt(1, 0));
  hub.onDatagram(b.data(), b.size(), r2.address, 2 * kMs, out);
  EXPECT_TRUE(out.empty());
  const auto again = r2.propose(auth, poseAt(2, 0));  // the later proposal replaces it
  hub.onDatagram(again.data(), again.size(), r2.address, 3 * kMs, out);
  const auto b3 = r3.propose(auth, poseAt(0, 0));
  hub.onDatagram(b3.data(), b3.size(), r3.address, 3 * kMs, out);
  const auto got = r2.receive(auth, out);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NEAR(got[0].w_T_obj_d.p[0], 1.0f, 1e-6f);
}

TEST_F(HubCoreTest, ReplayedAndDuplicatedProposalsAreNeverApplied) {
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  std::vector<Outgoing> out;
  const auto old2 = r2.propose(auth, poseAt(5, 0));
  hub.onDatagram(old2.data(), old2.size(), r2.address, kMs, out);
  const auto b3 = r3.propose(auth, poseAt(0, 0));
  hub.onDatagram(b3.data(), b3.size(), r3.address, kMs, out);
  ASSERT_EQ(r2.receive(auth, out).size(), 1u);
  const std::uint64_t rounds = hub.stats().rounds;
  out.clear();
  const std::uint64_t stale = hub.stats().drops[wire::DropReason::kStale];
  hub.onDatagram(old2.data(), old2.size(), r2.address, 2 * kMs, out);  // duplicate
  EXPECT_EQ(hub.stats().drops[wire::DropReason::kDuplicate], 1u);
  const auto newer = r2.propose(auth, poseAt(0, 0));
  hub.onDatagram(newer.data(), newer.size(), r2.address, 2 * kMs, out);
  hub.onDatagram(old2.data(), old2.size(), r2.address, 2 * kMs, out);  // older cycle: replay
  EXPECT_EQ(hub.stats().drops[wire::DropReason::kStale], stale + 1);
  const auto b3b = r3.propose(auth, poseAt(0, 0));
  hub.onDatagram(b3b.data(), b3b.size(), r3.address, 2 * kMs, out);
  const auto got = r2.receive(auth, out);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(hub.stats().rounds, rounds + 1);
  EXPECT_NEAR(got[0].w_T_obj_d.p[0], 0.0f, 1e-6f) << "the replayed pose x = 5 was averaged";
}

TEST_F(HubCoreTest, ProposalsOfAnEarlierHubSessionAreNotApplied) {
  HubCore first(config, auth, kSession);
  join(first, 0);
  const auto captured = r2.propose(auth, poseAt(9, 0));
  HubCore second(config, auth, kSession + 1);  // the hub restarted
  std::vector<Outgoing> out;
  second.onDatagram(captured.data(), captured.size(), r2.address, 0, out);
  EXPECT_EQ(second.stats().proposals, 0u);
  EXPECT_EQ(second.stats().drops[wire::DropReason::kStale], 1u);
  EXPECT_EQ(second.stats().join_replies, 1u);
}

TEST_F(HubCoreTest, ReplayedProposalsFromOneSourceAreNotAmplified) {
  // A proposal captured in the hub's earlier session, replayed 1000 times in
  // one second with a forged source (the victim): every copy has a valid tag
  // and asks for a join reply (344 bytes for 94).
  HubCore first(config, auth, kSession);
  join(first, 0);
  const auto captured = r2.propose(auth, poseAt(9, 0));
  HubCore hub(config, auth, kSession + 1);  // the hub restarted
  const Endpoint victim{0x0A000001u, 5000};
  std::size_t bytes_in = 0;
  std::size_t bytes_out = 0;
  std::size_t replies = 0;
  constexpr int kCopies = 1000;
  for (int i = 0; i < kCopies; ++i) {
    std::vector<Outgoing> out;
    hub.onDatagram(captured.data(), captured.size(), victim, i * kMs, out);
    bytes_in += captured.size();
    for (const Outgoing& o : out) {
      EXPECT_EQ(o.to, victim);
      bytes_out += o.bytes.size();
      ++replies;
    }
  }
  // At most the burst at once and the rate after it, over the 0.999 s.
  const double allowed = config.join_reply_burst + config.join_reply_rate_hz * 0.999;
  EXPECT_GE(replies, 1u);
  EXPECT_LE(static_cast<double>(replies), allowed);
  EXPECT_LE(bytes_out, bytes_in / 10) << "the hub amplified the forged traffic";
  EXPECT_EQ(hub.stats().join_replies, replies);
  EXPECT_EQ(hub.stats().join_replies_limited, kCopies - replies);
  EXPECT_EQ(hub.stats().proposals, 0u);

  // The genuine robots, from their own addresses, still join at once (their
  // first proposal to the new session gets its join reply) and the team
  // agrees in the next cycle.
  for (FakeRobot* r : {&r2, &r3}) {
    std::vector<Outgoing> out;
    const auto b = r->propose(auth, poseAt(0, 0));
    hub.onDatagram(b.data(), b.size(), r->address, kCopies * kMs, out);
    ASSERT_EQ(r->receive(auth, out).size(), 1u);
    ASSERT_EQ(r->hub_session, kSession + 1);
  }
  const auto got = cycle(hub, (kCopies + 10) * kMs, poseAt(0, 0), poseAt(0, 0));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kOk, 0);
}

TEST(ReplyLimiter, BurstThenRatePerSourceAndABoundedTable) {
  ReplyLimiter limiter(2.0, 3.0, 2);  // 3 at once, then 2 per second; 2 sources
  const Endpoint a{1, 1}, b{2, 2}, c{3, 3};
  int granted = 0;
  for (int i = 0; i < 10; ++i) granted += limiter.allow(a, 0) ? 1 : 0;
  EXPECT_EQ(granted, 3);
  EXPECT_FALSE(limiter.allow(a, 400 * kMs));  // 0.8 tokens
  EXPECT_TRUE(limiter.allow(a, 500 * kMs));   // 1 token after 0.5 s
  EXPECT_TRUE(limiter.allow(b, 500 * kMs));   // its own bucket
  // The table is full (a, b) and neither has refilled: c gets nothing...
  EXPECT_FALSE(limiter.allow(c, 600 * kMs));
  // ...until a's bucket is full again (1.5 s of silence after 0.5 s).
  EXPECT_TRUE(limiter.allow(c, 2100 * kMs));
}

TEST_F(HubCoreTest, ForgedAndUnknownDatagramsAreCountedByReason) {
  HubCore hub(config, auth, kSession);
  linux_target::SodiumAuthenticator wrong(keyOf(9));
  std::vector<Outgoing> out;
  const auto forged = r2.propose(wrong, poseAt(0, 0));
  hub.onDatagram(forged.data(), forged.size(), r2.address, 0, out);
  FakeRobot stranger{9, 1u, Endpoint{0x7F000001u, 40009}};
  const auto s = stranger.propose(auth, poseAt(0, 0));
  hub.onDatagram(s.data(), s.size(), stranger.address, 0, out);
  const std::uint8_t junk[3] = {1, 2, 3};
  hub.onDatagram(junk, sizeof junk, r2.address, 0, out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(hub.stats().drops[wire::DropReason::kTag], 1u);
  EXPECT_EQ(hub.stats().drops[wire::DropReason::kUnknownRobot], 1u);
  EXPECT_EQ(hub.stats().drops[wire::DropReason::kSize], 1u);
}

TEST_F(HubCoreTest, SilentRobotMakesTheHubHoldThenResume) {
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  const auto agreed = cycle(hub, kMs, poseAt(0.2f, 0), poseAt(0.4f, 0));
  ASSERT_EQ(agreed.size(), 1u);
  // Robot 3 falls silent; robot 2 keeps proposing something else.
  std::vector<Outgoing> out;
  const auto b = r2.propose(auth, poseAt(3, 0));
  hub.onDatagram(b.data(), b.size(), r2.address, 2 * kMs, out);
  hub.tick(40 * kMs, out);
  EXPECT_TRUE(r2.receive(auth, out).empty()) << "a round before the timeout";
  const auto b_later = r2.propose(auth, poseAt(3, 0));
  hub.onDatagram(b_later.data(), b_later.size(), r2.address, 45 * kMs, out);
  hub.tick(52 * kMs, out);
  auto held = r2.receive(auth, out);
  ASSERT_EQ(held.size(), 1u);
  EXPECT_TRUE(hub.faulted());
  EXPECT_EQ(held[0].flags & (wire::agreement_flags::kHolding | wire::agreement_flags::kFault),
            wire::agreement_flags::kHolding | wire::agreement_flags::kFault);
  EXPECT_EQ(held[0].w_T_obj_d.p, agreed[0].w_T_obj_d.p) << "the held pose moved";
  EXPECT_EQ(held[0].entryFor(3)->flags & wire::entry_flags::kLive, 0);
  // While holding, robot 2 alone gets a (held) agreement every cycle.
  for (int i = 0; i < 3; ++i) {
    out.clear();
    const auto again = r2.propose(auth, poseAt(3, 0));
    hub.onDatagram(again.data(), again.size(), r2.address, (61 + i) * kMs, out);
    held = r2.receive(auth, out);
    ASSERT_EQ(held.size(), 1u);
    EXPECT_EQ(held[0].w_T_obj_d.p, agreed[0].w_T_obj_d.p);
  }
  // Robot 3 is back with a fresh proposal: the next round averages again.
  out.clear();
  const auto back = r3.propose(auth, poseAt(1, 0));
  hub.onDatagram(back.data(), back.size(), r3.address, 70 * kMs, out);
  EXPECT_TRUE(out.empty()) << "robot 2's proposal of this round is still due";
  const auto b2 = r2.propose(auth, poseAt(3, 0));
  hub.onDatagram(b2.data(), b2.size(), r2.address, 71 * kMs, out);
  const auto resumed = r2.receive(auth, out);
  ASSERT_EQ(resumed.size(), 1u);
  EXPECT_FALSE(hub.faulted());
  EXPECT_NE(resumed[0].flags & wire::agreement_flags::kOk, 0);
  EXPECT_EQ(resumed[0].flags & wire::agreement_flags::kFault, 0);
  EXPECT_NEAR(resumed[0].w_T_obj_d.p[0], 2.0f, 1e-6f);
  EXPECT_EQ(hub.stats().timeouts, 1u);
}

TEST_F(HubCoreTest, RestartedRobotRebindsAndItsEarlierRunCannotComeBack) {
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  (void)cycle(hub, kMs, poseAt(0, 0), poseAt(0, 0));
  const auto old_run = r3.propose(auth, poseAt(7, 0));  // captured, never delivered
  // Robot 3 restarts with a new session and rejoins.
  FakeRobot fresh{3, 2003u, r3.address};
  std::vector<Outgoing> out;
  const auto hello = fresh.propose(auth, poseAt(0, 0));
  hub.onDatagram(hello.data(), hello.size(), fresh.address, 2 * kMs, out);
  ASSERT_EQ(fresh.receive(auth, out).size(), 1u);
  out.clear();
  const auto b2 = r2.propose(auth, poseAt(1, 0));
  hub.onDatagram(b2.data(), b2.size(), r2.address, 3 * kMs, out);
  const auto f = fresh.propose(auth, poseAt(1, 0));
  hub.onDatagram(f.data(), f.size(), fresh.address, 3 * kMs, out);
  ASSERT_EQ(fresh.receive(auth, out).size(), 1u);
  // The earlier run's datagram (older round echo) cannot rebind or be averaged.
  out.clear();
  const auto b2b = r2.propose(auth, poseAt(1, 0));
  hub.onDatagram(b2b.data(), b2b.size(), r2.address, 4 * kMs, out);
  hub.onDatagram(old_run.data(), old_run.size(), r3.address, 4 * kMs, out);
  EXPECT_GE(hub.stats().drops[wire::DropReason::kStale], 1u);
  const auto f2 = fresh.propose(auth, poseAt(1, 0));
  hub.onDatagram(f2.data(), f2.size(), fresh.address, 4 * kMs, out);
  const auto got = fresh.receive(auth, out);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NEAR(got[0].w_T_obj_d.p[0], 1.0f, 1e-6f);
  EXPECT_EQ(got[0].entryFor(3)->robot_session, 2003u);
}

TEST_F(HubCoreTest, ObstaclesAndTheirStaleFlagReachEveryAgreement) {
  config.obstacles = {Obstacle<double>::point({0.5, 0.0, 0.3}),
                      Obstacle<double>::line({0.2, 0.0, 0.0}, {0.0, 2.0, 0.0})};
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  auto got = cycle(hub, kMs, poseAt(0, 0), poseAt(0, 0));
  ASSERT_EQ(got.size(), 1u);
  ASSERT_EQ(got[0].obstacle_count, 2);
  EXPECT_EQ(got[0].obstacles[1].kind, ObstacleKind::kLine);
  EXPECT_FLOAT_EQ(got[0].obstacles[1].dir[1], 1.0f);
  EXPECT_EQ(got[0].flags & wire::agreement_flags::kObstaclesStale, 0);
  hub.setObstacles({Obstacle<double>::point({1.0, 1.0, 1.0})}, true);
  got = cycle(hub, 2 * kMs, poseAt(0, 0), poseAt(0, 0));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].obstacle_count, 1);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kObstaclesStale, 0);
}

TEST_F(HubCoreTest, StaleObstaclesHoldTheTeamWhenALaserFeedsThem) {
  config.hold_when_obstacles_stale = true;
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  // A laser-fed hub starts stale: the team waits (no pose yet) until the
  // laser has delivered a list.
  auto got = cycle(hub, kMs / 2, poseAt(0.2f, 0), poseAt(0.4f, 0));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].flags & (wire::agreement_flags::kOk | wire::agreement_flags::kHasPose), 0);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kObstaclesStale, 0);
  hub.setObstacles({}, false);
  got = cycle(hub, kMs, poseAt(0.2f, 0), poseAt(0.4f, 0));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kOk, 0);
  EXPECT_NEAR(got[0].w_T_obj_d.p[0], 0.3f, 1e-6f);
  // The laser goes stale: rounds still complete, but hold the last mean.
  hub.setObstacles({Obstacle<double>::point({1.0, 1.0, 1.0})}, true);
  for (int k = 0; k < 3; ++k) {
    got = cycle(hub, (2 + k) * kMs, poseAt(0.6f, 0), poseAt(0.8f, 0));
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0].flags & wire::agreement_flags::kOk, 0);
    EXPECT_NE(got[0].flags & wire::agreement_flags::kHolding, 0);
    EXPECT_NE(got[0].flags & wire::agreement_flags::kFault, 0);
    EXPECT_NE(got[0].flags & wire::agreement_flags::kObstaclesStale, 0);
    EXPECT_NEAR(got[0].w_T_obj_d.p[0], 0.3f, 1e-6f);
    EXPECT_EQ(got[0].obstacle_count, 1);  // the last known list, flagged stale
  }
  EXPECT_EQ(hub.stats().rounds_stale, 4u);  // the first round and these three
  EXPECT_TRUE(hub.faulted());
  // Fresh again: the next round averages the latest proposals.
  hub.setObstacles({}, false);
  got = cycle(hub, 6 * kMs, poseAt(0.6f, 0), poseAt(0.8f, 0));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kOk, 0);
  EXPECT_EQ(got[0].flags & (wire::agreement_flags::kHolding | wire::agreement_flags::kFault |
                            wire::agreement_flags::kObstaclesStale),
            0);
  EXPECT_NEAR(got[0].w_T_obj_d.p[0], 0.7f, 1e-6f);
  EXPECT_FALSE(hub.faulted());
}

TEST_F(HubCoreTest, AStaticListFlaggedStaleDoesNotHoldWithoutALaser) {
  config.obstacles_stale = true;
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  const auto got = cycle(hub, kMs, poseAt(0.2f, 0), poseAt(0.4f, 0));
  ASSERT_EQ(got.size(), 1u);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kOk, 0);
  EXPECT_NE(got[0].flags & wire::agreement_flags::kObstaclesStale, 0);
}

TEST_F(HubCoreTest, RobotViewsCarryTheLatestProposalsPois) {
  HubCore hub(config, auth, kSession);
  join(hub, 0);
  (void)cycle(hub, kMs, poseAt(0.2f, 0), poseAt(0.4f, 0));
  const auto views = hub.robotViews();
  ASSERT_EQ(views.size(), 2u);
  EXPECT_EQ(views[0].id, 2);
  EXPECT_TRUE(views[0].bound);
  EXPECT_TRUE(views[0].live);
  EXPECT_NEAR(views[0].latest.w_T_obj_d0.p[0], 0.2f, 1e-6f);
  EXPECT_EQ(views[1].latest.cycle, r3.cycle);
}

}  // namespace
}  // namespace coop::hub
