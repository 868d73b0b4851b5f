// The node with the paper's planner (CoopPlanner) and a real HubCore, in
// memory: the team moves the object toward the goal under one agreement per
// cycle, the grasp stays consistent, each reference keeps GroupOptim's object
// pose while its self-motion is rate-limited, and a cycle allocates nothing.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "coop/hub/hub_core.hpp"
#include "coop/linux/sodium_authenticator.hpp"
#include "coop/node/planner_adapter.hpp"
#include "coop/node/robot_node.hpp"
#include "support/allocation_counter.hpp"
#include "support/self_motion.hpp"

namespace coop::node {
namespace {

using Planner = CoopPlanner<double>;
using Node = RobotNode<Planner>;
constexpr std::int64_t kMs = 1000000;

class PaperTeam {
 public:
  explicit PaperTeam(int n) : auth_(key()) {
    std::array<RobotSetup<double>, kMaxRobots> setups{};
    paperTeam<double>(n, setups, w_T_obj0_);
    hub::HubConfig cfg;
    cfg.key_file = "unused";
    for (int i = 0; i < n; ++i) cfg.robots.push_back(static_cast<std::uint8_t>(i + 1));
    hub_ = std::make_unique<hub::HubCore>(cfg, auth_, 99);
    Params<double> params = paperParams<double>();
    params.T_itr = 0.5;  // 50 steps: enough to move, fast in sanitizer builds
    for (int i = 0; i < n; ++i) {
      planners_.push_back(std::make_unique<Planner>(setups[static_cast<std::size_t>(i)], params));
      NodeConfig nc;
      nc.robot_id = static_cast<std::uint8_t>(i + 1);
      nc.robot_session = static_cast<std::uint32_t>(10 + i);
      nodes_.push_back(std::make_unique<Node>(nc, auth_, *planners_.back()));
      setups_.push_back(setups[static_cast<std::size_t>(i)]);
      JointVector<double> q;
      for (int k = 0; k < 7; ++k) q(k) = PandaModel::kQReady[static_cast<std::size_t>(k)];
      q_.push_back(q);
    }
    goal_ = w_T_obj0_;
    goal_.p += Vec3<double>(0.05, 0.0, 0.05);
  }
  static linux_target::Key key() {
    linux_target::Key k{};
    k.fill(7);
    return k;
  }
  /// One lock-step cycle; the kinematic stand-in applies every reference.
  std::vector<CycleReport<double>> step(std::int64_t now) {
    std::vector<CycleReport<double>> reports(nodes_.size());
    std::vector<hub::Outgoing> out;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      std::size_t n = 0;
      reports[i] = nodes_[i]->beginCycle(q_[i], goal_, buf_.data(), buf_.size(), n);
      hub_->onDatagram(buf_.data(), n, endpoint(i), now, out);
    }
    for (const hub::Outgoing& o : out)
      for (std::size_t i = 0; i < nodes_.size(); ++i)
        if (o.to == endpoint(i)) (void)nodes_[i]->onDatagram(o.bytes.data(), o.bytes.size(), now);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      JointVector<double> q_ref;
      nodes_[i]->finishCycle(q_[i], now, q_ref, reports[i]);
      q_[i] = q_ref;
    }
    return reports;
  }
  static hub::Endpoint endpoint(std::size_t i) {
    return hub::Endpoint{0x7F000001u, static_cast<std::uint16_t>(40000 + i)};
  }
  Transform<double> objectAt(std::size_t i) const {
    KinematicsData<double> kin;
    forwardKinematics(kin, q_[i]);
    return setups_[i].w_T_b * objectPose(kin, setups_[i].ee_T_obj);
  }

  linux_target::SodiumAuthenticator auth_;
  Transform<double> w_T_obj0_, goal_;
  std::unique_ptr<hub::HubCore> hub_;
  std::vector<std::unique_ptr<Planner>> planners_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<RobotSetup<double>> setups_;
  std::vector<JointVector<double>> q_;
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf_{};
};

TEST(PlannerNode, TeamCarriesTheObjectTowardTheGoalUnderOneAgreement) {
  PaperTeam team(2);
  team.step(0);  // join
  const double start = (team.objectAt(0).p - team.goal_.p).norm();
  for (int c = 1; c <= 30; ++c) {
    const auto r = team.step(c * kMs);
    ASSERT_EQ(r[0].mode, CycleMode::kAgreed) << "cycle " << c;
    ASSERT_EQ(r[1].mode, CycleMode::kAgreed);
    EXPECT_EQ(r[0].round, r[1].round);
    EXPECT_EQ(r[0].w_T_obj_d_wire.p, r[1].w_T_obj_d_wire.p);
    EXPECT_EQ(r[0].group_status, Status::kOk);
  }
  // Both arms hold the object at (nearly) the same pose: the grasp stays consistent.
  const Transform<double> a = team.objectAt(0);
  const Transform<double> b = team.objectAt(1);
  EXPECT_LT((a.p - b.p).norm(), 2e-3);
  EXPECT_LT(logSO3<double>(a.R * b.R.transpose()).norm(), 2e-3);
  EXPECT_LT((a.p - team.goal_.p).norm(), 0.5 * start) << "the object did not approach the goal";
}

TEST(PlannerNode, EachReferenceKeepsTheObjectPoseAndSwingsNoFasterThanTheSelfMotionLimit) {
  PaperTeam team(2);
  // Each arm starts 0.4 rad along its self-motion from the ready pose (same
  // object pose): GroupOptim's pull back toward q_mpb swings every cycle's
  // optimum along the self-motion by more than the limit allows.
  for (std::size_t i = 0; i < 2; ++i) {
    const RobotSetup<double>& s = team.setups_[i];
    JointVector<double> e = JointVector<double>::Zero();
    e(2) = 1.0;
    const JointVector<double> n = test::nullSpacePart<PandaModel>(s, team.q_[i], e);
    const Transform<double> pose = test::baseObjectPose<PandaModel>(s, team.q_[i]);
    team.q_[i] = test::projectedOnto<PandaModel>(
        s, pose, JointVector<double>(team.q_[i] + 0.4 / n.cwiseAbs().maxCoeff() * n));
  }
  team.step(0);  // join
  std::array<JointVector<double>, 2> previous{team.q_[0], team.q_[1]};
  const Params<double> defaults;
  int limited = 0;
  for (int c = 1; c <= 20; ++c) {
    const auto r = team.step(c * kMs);
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_EQ(r[i].mode, CycleMode::kAgreed) << "cycle " << c;
      ASSERT_EQ(r[i].group_status, Status::kOk);
      const Planner& planner = *team.planners_[i];
      // The reference's object pose is GroupOptim's, to rounding.
      const Transform<double> at_ref = team.objectAt(i);
      const Transform<double>& planned = planner.lastGroup().w_T_obj;
      EXPECT_LT((at_ref.p - planned.p).norm(), 1e-12) << "cycle " << c << " robot " << i;
      EXPECT_LT(logSO3<double>(at_ref.R * planned.R.transpose()).norm(), 1e-12);
      // Along the self-motion no joint moved more than the limit per cycle.
      const JointVector<double> n = test::nullSpacePart<PandaModel>(
          team.setups_[i], previous[i], JointVector<double>(team.q_[i] - previous[i]));
      for (int k = 0; k < 7; ++k)
        EXPECT_LE(std::abs(n(k)), 1.05 * defaults.self_motion_rate *
                                      PandaModel::kQdotMax[std::size_t(k)] *
                                      defaults.reference_period)
            << "cycle " << c << " robot " << i << " joint " << k;
      limited += planner.lastSelfMotion().applied ? 1 : 0;
      previous[i] = team.q_[i];
    }
  }
  EXPECT_GE(limited, 20) << "the swing was never limited: the test does not test the limit";
}

TEST(PlannerNode, ACycleWithThePaperPlannerAllocatesNothing) {
  PaperTeam team(2);
  team.step(0);
  team.step(kMs);
  std::size_t node_allocations = 0;
  for (int c = 2; c < 5; ++c) {
    std::array<std::array<std::uint8_t, wire::kMaxDatagramBytes>, 2> sent{};
    std::array<std::size_t, 2> n{};
    std::array<CycleReport<double>, 2> reports;
    {
      test::AllocationScope scope;
      for (std::size_t i = 0; i < 2; ++i)
        reports[i] = team.nodes_[i]->beginCycle(team.q_[i], team.goal_, sent[i].data(),
                                                sent[i].size(), n[i]);
      node_allocations += scope.count();
    }
    std::vector<hub::Outgoing> out;  // the hub may allocate; it is not under test here
    for (std::size_t i = 0; i < 2; ++i)
      team.hub_->onDatagram(sent[i].data(), n[i], PaperTeam::endpoint(i), c * kMs, out);
    ASSERT_EQ(out.size(), 2u);
    {
      test::AllocationScope scope;
      for (std::size_t i = 0; i < 2; ++i) {
        const hub::Outgoing& o = out[i].to == PaperTeam::endpoint(i) ? out[i] : out[1 - i];
        (void)team.nodes_[i]->onDatagram(o.bytes.data(), o.bytes.size(), c * kMs);
        JointVector<double> q_ref;
        team.nodes_[i]->finishCycle(team.q_[i], c * kMs, q_ref, reports[i]);
        team.q_[i] = q_ref;
      }
      node_allocations += scope.count();
    }
    EXPECT_EQ(reports[0].mode, CycleMode::kAgreed);
  }
  EXPECT_EQ(node_allocations, 0u);
}

}  // namespace
}  // namespace coop::node
