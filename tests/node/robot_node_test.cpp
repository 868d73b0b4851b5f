#include "coop/node/robot_node.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "coop/hub/hub_core.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/node/memory_transport.hpp"
#include "fake_planner.hpp"
#include "support/allocation_counter.hpp"

namespace coop::node {
namespace {

using test::FakePlanner;
using Node = RobotNode<FakePlanner>;
using Joints = FakePlanner::Joints;
constexpr std::int64_t kMs = 1000000;

linux_target::Key keyOf(std::uint8_t seed) {
  linux_target::Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(seed * 5 + i);
  return k;
}

/// A team of nodes and a real HubCore, in memory, stepped in lock-step:
/// every node proposes, the hub answers, every node finishes its cycle.
class Team {
 public:
  explicit Team(std::size_t n, std::uint64_t hub_session = 77) : auth_(keyOf(1)) {
    hub::HubConfig cfg;
    cfg.key_file = "unused";
    cfg.robot_timeout_ns = 20 * kMs;
    for (std::size_t i = 0; i < n; ++i) cfg.robots.push_back(static_cast<std::uint8_t>(i + 2));
    config_ = cfg;
    hub_ = std::make_unique<hub::HubCore>(cfg, auth_, hub_session);
    planners_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      planners_[i].offset = Vec3<double>(0.1 * static_cast<double>(i), 0.0, 0.0);
      NodeConfig nc;
      nc.robot_id = static_cast<std::uint8_t>(i + 2);
      nc.robot_session = static_cast<std::uint32_t>(1000 + i);
      nc.hold_timeout_ns = 10 * kMs;
      nodes_.push_back(std::make_unique<Node>(nc, auth_, planners_[i]));
    }
  }

  /// One lock-step cycle at time now; a robot in `silent` neither sends nor receives.
  std::vector<CycleReport<double>> step(std::int64_t now, std::vector<bool> silent = {},
                                        bool hub_up = true) {
    silent.resize(nodes_.size(), false);
    std::vector<CycleReport<double>> reports(nodes_.size());
    std::vector<hub::Outgoing> out;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      std::array<std::uint8_t, wire::kMaxDatagramBytes> buf{};
      std::size_t n = 0;
      reports[i] = nodes_[i]->beginCycle(q_, goal_, buf.data(), buf.size(), n);
      if (silent[i] || !hub_up || n == 0) continue;
      sent_.push_back(std::vector<std::uint8_t>(buf.begin(), buf.begin() + static_cast<long>(n)));
      hub_->onDatagram(buf.data(), n, endpoint(i), now, out);
    }
    if (hub_up) hub_->tick(now, out);
    for (const hub::Outgoing& o : out) {
      delivered_.push_back(o);
      for (std::size_t i = 0; i < nodes_.size(); ++i)
        if (o.to == endpoint(i) && !silent[i])
          (void)nodes_[i]->onDatagram(o.bytes.data(), o.bytes.size(), now);
    }
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      Joints q_ref;
      nodes_[i]->finishCycle(q_, now, q_ref, reports[i]);
      refs_.push_back(q_ref);
    }
    return reports;
  }

  static hub::Endpoint endpoint(std::size_t i) {
    return hub::Endpoint{0x7F000001u, static_cast<std::uint16_t>(50000 + i)};
  }

  linux_target::SodiumAuthenticator auth_;
  hub::HubConfig config_;
  std::unique_ptr<hub::HubCore> hub_;
  std::vector<FakePlanner> planners_;
  std::vector<std::unique_ptr<Node>> nodes_;
  Joints q_ = Joints::Zero();
  Transform<double> goal_ = Transform<double>::fromTranslation({0.5, 0.0, 0.4});
  std::vector<std::vector<std::uint8_t>> sent_;
  std::vector<hub::Outgoing> delivered_;
  std::vector<Joints> refs_;
};

TEST(RobotNode, WaitsWithoutMovingUntilAPoseIsAgreed) {
  linux_target::SodiumAuthenticator auth(keyOf(1));
  FakePlanner planner;
  Node node(NodeConfig{}, auth, planner);
  ManualClock clock;
  DatagramQueue<4> nowhere;
  MemoryTransport<4> transport(nowhere, clock);
  Joints q = Joints::Constant(0.3);
  Joints q_ref = Joints::Zero();
  const auto r = node.runCycle(transport, clock, q, Transform<double>::identity(), q_ref);
  EXPECT_EQ(r.mode, CycleMode::kWaiting);
  EXPECT_TRUE(r.proposal_sent);
  EXPECT_EQ(q_ref, q) << "moved without an agreement";
  EXPECT_EQ(planner.follows, 0);
  EXPECT_EQ(nowhere.size(), 1u);
  EXPECT_EQ(clock.nowNs(), NodeConfig{}.agreement_deadline_ns);
}

TEST(RobotNode, TeamUsesTheSameAgreementEveryCycle) {
  Team team(3);
  team.step(0);  // join replies teach the session
  for (int c = 1; c <= 20; ++c) {
    team.goal_.p.z() = 0.4 + 0.01 * c;
    const auto reports = team.step(c * kMs);
    for (const auto& r : reports) {
      ASSERT_EQ(r.mode, CycleMode::kAgreed) << "cycle " << c;
      EXPECT_EQ(r.round, reports[0].round);
      EXPECT_EQ(r.w_T_obj_d_wire.p, reports[0].w_T_obj_d_wire.p);
      EXPECT_EQ(r.w_T_obj_d_wire.q, reports[0].w_T_obj_d_wire.q);
      EXPECT_NE(r.hub_flags & wire::agreement_flags::kOk, 0);
    }
    // The agreement is the mean of this cycle's proposals: offsets 0, 0.1, 0.2 -> +0.1.
    EXPECT_NEAR(reports[0].w_T_obj_d.p.x(), 0.6, 1e-6);
    EXPECT_NEAR(reports[0].w_T_obj_d.p.z(), 0.4 + 0.01 * c, 1e-6);
    for (std::size_t i = 0; i < 3; ++i) {
      const Joints& q_ref = team.refs_[team.refs_.size() - 3 + i];
      EXPECT_NEAR(q_ref(0), 0.6, 1e-6) << "GroupOptim did not run under the agreement";
    }
  }
  for (const auto& n : team.nodes_) EXPECT_EQ(n->drops().total(), 0u);
}

TEST(RobotNode, HoldsTheLastAgreedPoseWhenTheHubFallsSilent) {
  Team team(2);
  team.step(0);
  const auto agreed = team.step(kMs);
  ASSERT_EQ(agreed[0].mode, CycleMode::kAgreed);
  team.goal_.p.x() = 3.0;  // the goal moves during the outage: nobody follows it
  std::vector<CycleMode> modes;
  for (int c = 2; c < 30; ++c) {
    const auto r = team.step(c * kMs, {}, /*hub_up=*/false);
    modes.push_back(r[0].mode);
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_EQ(r[i].w_T_obj_d_wire.p, agreed[0].w_T_obj_d_wire.p);
      EXPECT_NEAR(team.refs_.back()(0), agreed[0].w_T_obj_d.p.x(), 1e-12);
    }
  }
  EXPECT_EQ(modes.front(), CycleMode::kLate);
  EXPECT_EQ(modes.back(), CycleMode::kHolding);
  // The hub is back (same run): the team resumes and follows the goal again.
  const auto resumed = team.step(30 * kMs);
  EXPECT_EQ(resumed[0].mode, CycleMode::kAgreed);
  EXPECT_NEAR(resumed[0].w_T_obj_d.p.x(), 3.05, 1e-6);
}

TEST(RobotNode, OneSilentRobotMakesTheOthersHoldUntilItReturns) {
  Team team(3);
  team.step(0);
  const auto agreed = team.step(kMs);
  team.goal_.p.x() = 1.0;
  bool saw_hub_fault = false;
  for (int c = 2; c < 40; ++c) {
    const auto r = team.step(c * kMs, {false, true, false});
    for (std::size_t i : {0u, 2u}) {
      ASSERT_TRUE(r[i].has_pose);
      EXPECT_EQ(r[i].w_T_obj_d_wire.p, agreed[0].w_T_obj_d_wire.p) << "moved during the fault";
      saw_hub_fault = saw_hub_fault || (r[i].mode == CycleMode::kAgreed &&
                                        (r[i].hub_flags & wire::agreement_flags::kFault) != 0);
    }
  }
  EXPECT_TRUE(saw_hub_fault) << "the hub never reported the fault";
  EXPECT_TRUE(team.hub_->faulted());
  team.step(40 * kMs);  // robot 3 is back: its proposal is fresh
  const auto back = team.step(41 * kMs);
  for (const auto& r : back) {
    EXPECT_EQ(r.mode, CycleMode::kAgreed);
    EXPECT_NE(r.hub_flags & wire::agreement_flags::kOk, 0);
    EXPECT_NEAR(r.w_T_obj_d.p.x(), 1.1, 1e-6);
  }
  EXPECT_FALSE(team.hub_->faulted());
}

TEST(RobotNode, NeverAppliesReplayedForgedOrNonFiniteAgreements) {
  Team team(2);
  team.step(0);
  team.step(kMs);
  const hub::Outgoing captured = team.delivered_.back();  // an agreement of cycle 2
  Node& node = *team.nodes_[team.delivered_.back().to == Team::endpoint(0) ? 0 : 1];
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf{};
  std::size_t n = 0;
  auto report = node.beginCycle(team.q_, team.goal_, buf.data(), buf.size(), n);
  EXPECT_EQ(node.onDatagram(captured.bytes.data(), captured.bytes.size(), 3 * kMs),
            wire::DropReason::kStale);
  // Forged: the same content under another key.
  wire::Agreement a;
  ASSERT_EQ(wire::decodeAgreement(captured.bytes.data(), captured.bytes.size(), team.auth_, a),
            wire::DropReason::kNone);
  for (std::size_t i = 0; i < a.entry_count; ++i) a.entries[i].cycle = node.cycle();
  a.round += 100;
  a.w_T_obj_d.p[0] = 42.0f;
  linux_target::SodiumAuthenticator wrong(keyOf(2));
  std::array<std::uint8_t, wire::kAgreementBytes> forged{};
  ASSERT_EQ(wire::encodeAgreement(a, wrong, forged.data(), forged.size(), n), Status::kOk);
  EXPECT_EQ(node.onDatagram(forged.data(), forged.size(), 3 * kMs), wire::DropReason::kTag);
  // Authentic but with a NaN position (tagged by hand: the encoder refuses NaN).
  std::array<std::uint8_t, wire::kAgreementBytes> nan_bytes{};
  ASSERT_EQ(wire::encodeAgreement(a, team.auth_, nan_bytes.data(), nan_bytes.size(), n),
            Status::kOk);
  wire::ByteWriter w(nan_bytes.data() + 20, 4);
  w.f32(std::numeric_limits<float>::quiet_NaN());
  team.auth_.tag(nan_bytes.data(), wire::kAgreementBodyBytes,
                 nan_bytes.data() + wire::kAgreementBodyBytes);
  EXPECT_EQ(node.onDatagram(nan_bytes.data(), nan_bytes.size(), 3 * kMs),
            wire::DropReason::kNonFinite);
  Joints q_ref;
  node.finishCycle(team.q_, 3 * kMs, q_ref, report);
  EXPECT_EQ(report.mode, CycleMode::kLate);
  EXPECT_TRUE(std::isfinite(q_ref(0)));
  EXPECT_NE(q_ref(0), 42.0);
  // The genuine one (authentic, this cycle) would have been applied:
  EXPECT_EQ(node.drops()[wire::DropReason::kStale], 1u);
  EXPECT_EQ(node.drops()[wire::DropReason::kTag], 1u);
  EXPECT_EQ(node.drops()[wire::DropReason::kNonFinite], 1u);
}

TEST(RobotNode, DuplicatedAgreementIsAppliedOnce) {
  Team team(2);
  team.step(0);
  const std::uint64_t before = team.nodes_[0]->accepted();
  team.step(kMs);
  const hub::Outgoing last = team.delivered_.back();
  Node& node = *team.nodes_[last.to == Team::endpoint(0) ? 0 : 1];
  EXPECT_EQ(node.onDatagram(last.bytes.data(), last.bytes.size(), kMs),
            wire::DropReason::kDuplicate);
  EXPECT_EQ(team.nodes_[0]->accepted(), before + 1);
}

TEST(RobotNode, AgreementsOfAnEarlierRunOfTheRobotAreStale) {
  Team team(2);
  team.step(0);
  team.step(kMs);
  const hub::Outgoing old = team.delivered_.back();
  const std::size_t idx = old.to == Team::endpoint(0) ? 0 : 1;
  // The robot restarts: same id, new session, cycles from 1 again.
  NodeConfig nc = team.nodes_[idx]->config();
  nc.robot_session += 1;
  Node restarted(nc, team.auth_, team.planners_[idx]);
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf{};
  std::size_t n = 0;
  (void)restarted.beginCycle(team.q_, team.goal_, buf.data(), buf.size(), n);
  (void)restarted.beginCycle(team.q_, team.goal_, buf.data(), buf.size(), n);  // cycle 2, as old
  EXPECT_EQ(restarted.onDatagram(old.bytes.data(), old.bytes.size(), 2 * kMs),
            wire::DropReason::kStale);
}

TEST(RobotNode, PlannerFailureHoldsTheMeasuredJoints) {
  Team team(2);
  team.step(0);
  team.step(kMs);
  team.planners_[0].fail_group = true;
  team.q_ = Joints::Constant(0.25);
  const auto r = team.step(2 * kMs);
  EXPECT_EQ(r[0].mode, CycleMode::kPlannerError);
  EXPECT_EQ(team.refs_[team.refs_.size() - 2], team.q_);
  team.planners_[0].fail_group = false;
  team.planners_[1].fail_local = true;  // robot 3 cannot propose: it sends nothing
  const auto r2 = team.step(3 * kMs);
  EXPECT_FALSE(r2[1].proposal_sent);
  EXPECT_NE(r2[1].mode, CycleMode::kAgreed);
}

TEST(RobotNode, RunCycleOverMemoryTransportsIsHeapFree) {
  linux_target::SodiumAuthenticator auth(keyOf(1));
  FakePlanner planner;
  NodeConfig nc;
  nc.robot_id = 2;
  Node node(nc, auth, planner);
  ManualClock clock;
  DatagramQueue<4> to_hub;
  MemoryTransport<4> transport(to_hub, clock);
  Joints q = Joints::Zero();
  Joints q_ref;
  (void)node.runCycle(transport, clock, q, Transform<double>::identity(), q_ref);  // warm-up
  test::AllocationScope scope;
  for (int i = 0; i < 50; ++i) {
    std::array<std::uint8_t, wire::kMaxDatagramBytes> b{};
    while (to_hub.pop(b.data(), b.size()) > 0) {
    }
    (void)node.runCycle(transport, clock, q, Transform<double>::identity(), q_ref);
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace coop::node
