// The bench's peers (host_sim/bench): the exact constraint Jacobian of
// GroupOptim's NLP against central differences, and every derivative-based
// peer reaching coop's converged optimum within the protocol's tolerance on
// the paper scenario, stopped there (peer_comparison.hpp).
#include <gtest/gtest.h>

#include <random>

#include "group_problem.hpp"
#include "peer_comparison.hpp"

namespace coop::bench {
namespace {

TEST(BenchPeers, ConstraintJacobianMatchesCentralDifferences) {
  const Scenario<double> s = paperScenarios()[1];
  const PotentialProblem problem =
      makeGroupProblem(s.robot, paperParams<double>(), s.w_T_goal, s.obstacles);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  for (int n = 0; n < 10; ++n) {
    JointVector<double> q = s.q_now;
    for (int i = 0; i < PandaModel::kDof; ++i) q(i) += jitter(rng);
    Jacobian<double> J;
    (void)poseConstraint(problem, q, &J);
    EXPECT_LT((poseConstraintFd(problem, q) - J).cwiseAbs().maxCoeff(), 1e-8)
        << "at " << q.transpose();
  }
}

TEST(BenchPeers, EveryPeerReachesTheReferenceOnThePaperScenario) {
  std::vector<ScenarioComparison> all;
  ASSERT_TRUE(comparePeers({paperScenarios()[0]}, {}, all));
  ASSERT_EQ(all.size(), 1u);
  ASSERT_TRUE(all[0].local.usable());
  ASSERT_TRUE(all[0].group.usable());
  for (const Row& r : all[0].rows) {
    if (r.coop) continue;
    EXPECT_TRUE(r.run.reached()) << r.label << ": closest " << r.run.closest;
    EXPECT_LT(r.at_stop, kPeerTolerance) << r.label;
  }
}

}  // namespace
}  // namespace coop::bench
