// Each arm alone under its joint controller (the firmware's interpolator and
// PD law (15), compensation of its own links): it holds the ready pose and
// tracks a step in the reference within the joint velocity limits.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "coop/linux/sodium_authenticator.hpp"
#include "sim_robot.hpp"
#include "team_model.hpp"
#include "world.hpp"

namespace coop::sim {
namespace {

struct Arms {
  TeamLayout layout;
  std::string path;
  std::unique_ptr<World> world;
  linux_target::SodiumAuthenticator auth{linux_target::Key{}};
  std::vector<std::unique_ptr<SimArm<double>>> robots;

  explicit Arms(const std::vector<ArmModel>& team = {ArmModel::kPanda, ArmModel::kPanda})
      : layout(teamLayout(team, ObjectKind::kNone)) {
    path = testing::TempDir() + "/arms" + std::to_string(::getpid()) + ".xml";
    std::ofstream(path) << teamMjcf(layout);
    world = std::make_unique<World>(path, layout);
    for (int r = 0; r < 2; ++r) {
      node::NodeConfig nc;
      nc.robot_id = static_cast<std::uint8_t>(r + 1);
      const auto i = static_cast<std::size_t>(r);
      robots.push_back(makeSimArm<double>(team[i], nc, auth, layout.robots[i], true,
                                          layout.q_start[i], 0.001, [](auto&) {}));
    }
  }
  void step() {
    world->stepBegin();
    for (int r = 0; r < 2; ++r) {
      bool saturated = false;
      world->setTorque(r, robots[static_cast<std::size_t>(r)]->torque(
                              world->q(r), world->qdot(r), world->armBias(r), saturated));
    }
    world->stepEnd();
  }
  static node::CycleReport<double> agreed() {
    node::CycleReport<double> report;
    report.mode = node::CycleMode::kAgreed;
    return report;
  }
};

void expectHoldsTheReadyPose(Arms& arms) {
  const Vec3<double> tcp0 = arms.world->tcp(0).p;
  const Vec3<double> tcp1 = arms.world->tcp(1).p;
  double drift = 0.0;
  for (int step = 0; step < 5000; ++step) {
    arms.step();
    drift = std::max(drift, (arms.world->tcp(0).p - tcp0).norm());
    drift = std::max(drift, (arms.world->tcp(1).p - tcp1).norm());
  }
  EXPECT_LT(drift, 1e-3);
}

TEST(SimControl, EachArmHoldsTheReadyPoseWithinAMillimetreForFiveSeconds) {
  Arms arms;
  expectHoldsTheReadyPose(arms);
}

TEST(SimControl, PandaAndIiwaHoldTheirReadyPosesWithinAMillimetreForFiveSeconds) {
  Arms arms({ArmModel::kPanda, ArmModel::kIiwa14});
  expectHoldsTheReadyPose(arms);
}

/// Robot `which` tracks a step; returns its largest joint speed over its limits.
double trackStep(Arms& arms, int which, const std::array<double, 7>& qdot_max) {
  const auto w = static_cast<std::size_t>(which);
  const auto other = static_cast<std::size_t>(1 - which);
  JointVector<double> target = arms.layout.q_start[w];
  target(0) += 0.6;
  target(1) += 0.3;
  target(3) -= 0.4;
  target(6) -= 0.8;
  arms.robots[w]->applyReference(Arms::agreed(), target, 0.01);
  double worst_ratio = 0.0;
  for (int step = 0; step < 3000; ++step) {
    arms.step();
    const JointVector<double> v = arms.world->qdot(which);
    for (int k = 0; k < 7; ++k)
      worst_ratio = std::max(worst_ratio, std::abs(v(k)) / qdot_max[static_cast<std::size_t>(k)]);
  }
  EXPECT_LT((arms.world->q(which) - target).cwiseAbs().maxCoeff(), 5e-3);
  // The other arm did not move.
  EXPECT_LT(
      (arms.world->q(static_cast<int>(other)) - arms.layout.q_start[other]).cwiseAbs().maxCoeff(),
      1e-3);
  return worst_ratio;
}

TEST(SimControl, ArmTracksAStepInTheReferenceWithinItsVelocityLimits) {
  Arms arms;
  const double worst_ratio = trackStep(arms, 0, PandaModel::kQdotMax);
  EXPECT_LE(worst_ratio, 1.0);
  EXPECT_GT(worst_ratio, 0.5);  // it did move fast: the limit was the bound, not the gains
}

TEST(SimControl, IiwaTracksAStepInTheReferenceWithinItsVelocityLimits) {
  Arms arms({ArmModel::kPanda, ArmModel::kIiwa14});
  const double worst_ratio = trackStep(arms, 1, Iiwa14Model::kQdotMax);
  EXPECT_LE(worst_ratio, 1.0);
  EXPECT_GT(worst_ratio, 0.5);
}

TEST(SimControl, WaitingCycleHoldsTheSetPointInsteadOfTheMeasuredPose) {
  Arms arms;
  node::CycleReport<double> waiting;
  waiting.mode = node::CycleMode::kWaiting;
  JointVector<double> elsewhere = arms.layout.q_start[0];
  elsewhere(0) += 0.2;
  arms.robots[0]->applyReference(waiting, elsewhere, 0.01);
  for (int step = 0; step < 200; ++step) arms.step();
  EXPECT_LT((arms.world->q(0) - arms.layout.q_start[0]).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
}  // namespace coop::sim
