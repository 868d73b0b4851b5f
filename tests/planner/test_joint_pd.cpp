#include <gtest/gtest.h>

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/planner.hpp"

namespace coop {
namespace {

TEST(JointPd, TorqueMatchesAHandComputation) {
  const JointPdGains<double> gains = frankaExampleGains<double>();
  JointVector<double> q_d;
  JointVector<double> qdot_d = JointVector<double>::Zero();
  JointVector<double> q;
  JointVector<double> qdot;
  q_d << 0.1, -0.7, 0.0, -2.3, 0.0, 1.6, 0.8;
  q << 0.09, -0.71, 0.01, -2.31, 0.005, 1.59, 0.79;
  qdot << 0.1, 0.0, -0.2, 0.0, 0.1, 0.0, 0.3;
  JointVector<double> tau;
  bool saturated = true;
  ASSERT_EQ(jointPdTorque(gains, q_d, qdot_d, q, qdot, tau, saturated), Status::kOk);
  // tau_1 = 600 * (0.1 - 0.09) + 50 * (0 - 0.1) = 6 - 5 = 1 Nm, and so on.
  JointVector<double> expected;
  expected << 1.0, 6.0, -6.0 + 10.0, 6.0, -1.25 - 3.0, 1.5, 0.5 - 4.5;
  EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_FALSE(saturated);
}

TEST(JointPd, TorqueIsSaturatedAtTheLimits) {
  const JointPdGains<double> gains = frankaExampleGains<double>();
  const JointVector<double> zero = JointVector<double>::Zero();
  JointVector<double> q_d = zero;
  q_d(0) = 1.0;   // 600 Nm asked, 87 Nm allowed
  q_d(6) = -1.0;  // -50 Nm asked, -12 Nm allowed
  JointVector<double> tau;
  bool saturated = false;
  ASSERT_EQ(jointPdTorque(gains, q_d, zero, zero, zero, tau, saturated), Status::kOk);
  EXPECT_EQ(tau(0), 87.0);
  EXPECT_EQ(tau(6), -12.0);
  EXPECT_TRUE(saturated);
}

TEST(JointPd, EachModelIsSaturatedAtItsOwnTorqueLimits) {
  // The iiwa's limits (320 ... 40 Nm), not the Panda's (87 ... 12 Nm).
  JointPdGains<double, Iiwa14Model> gains;
  gains.kp.setConstant(1000.0);
  gains.kd.setZero();
  const JointVector<double, Iiwa14Model> zero = JointVector<double, Iiwa14Model>::Zero();
  JointVector<double, Iiwa14Model> q_d = zero;
  q_d(0) = 1.0;   // 1000 Nm asked, 320 Nm allowed
  q_d(4) = 0.1;   // 100 Nm asked: inside the iiwa's 110 Nm, beyond the Panda's 12
  q_d(6) = -1.0;  // -1000 Nm asked, -40 Nm allowed
  JointVector<double, Iiwa14Model> tau;
  bool saturated = false;
  ASSERT_EQ(jointPdTorque(gains, q_d, zero, zero, zero, tau, saturated), Status::kOk);
  EXPECT_EQ(tau(0), 320.0);
  EXPECT_DOUBLE_EQ(tau(4), 100.0);
  EXPECT_EQ(tau(6), -40.0);
  EXPECT_TRUE(saturated);
}

TEST(JointPd, NonFiniteInputLeavesTheTorqueAlone) {
  const JointPdGains<double> gains = frankaExampleGains<double>();
  JointVector<double> q = JointVector<double>::Zero();
  q(1) = std::numeric_limits<double>::quiet_NaN();
  JointVector<double> tau = JointVector<double>::Constant(3.0);
  bool saturated = false;
  EXPECT_EQ(
      jointPdTorque(gains, JointVector<double>::Zero().eval(), JointVector<double>::Zero().eval(),
                    q, JointVector<double>::Zero().eval(), tau, saturated),
      Status::kNonFinite);
  EXPECT_EQ(tau, JointVector<double>::Constant(3.0));
}

}  // namespace
}  // namespace coop
