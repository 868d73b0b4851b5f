#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "coop/planner.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_joints.hpp"
#include "support/reference_linalg.hpp"

namespace coop {
namespace {

using test::PaperScenario;

// The paper's pipeline for a whole team: LocalOptim per robot, the agreement,
// GroupOptim per robot.
struct TeamRun {
  std::array<LocalResult<double>, kMaxRobots> local{};
  std::array<GroupResult<double>, kMaxRobots> group{};
  Transform<double> agreed;
};

TeamRun runTeam(const PaperScenario<>& s, const Params<double>& params,
                const ObstacleSet<double>& obstacles) {
  TeamRun run;
  PlannerWorkspace<double> ws;
  PoseSet<double, kMaxRobots> proposals;
  for (int r = 0; r < s.count; ++r) {
    const auto k = std::size_t(r);
    EXPECT_EQ(localOptim(s.robots[k], params, ws, s.q_ready, s.w_T_obj, obstacles, run.local[k]),
              Status::kOk);
    EXPECT_EQ(proposals.push(run.local[k].w_T_obj_d0), Status::kOk);
  }
  EXPECT_EQ(agreeOnObjectPose(proposals, run.agreed), Status::kOk);
  for (int r = 0; r < s.count; ++r) {
    const auto k = std::size_t(r);
    EXPECT_EQ(groupOptim(s.robots[k], params, ws, s.q_ready, run.agreed, obstacles, run.group[k]),
              Status::kOk);
  }
  return run;
}

double rotationDistance(const Transform<double>& a, const Transform<double>& b) {
  return logSO3<double>(a.R * b.R.transpose()).norm();
}

TEST(GroupOptim, AtTheReadyPoseUnderItsOwnObjectPoseStaysAtQmpb) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  PlannerWorkspace<double> ws;
  ObstacleSet<double> none;
  GroupResult<double> out;
  ASSERT_EQ(groupOptim(s.robots[1], params, ws, s.q_ready, s.w_T_obj, none, out), Status::kOk);
  EXPECT_LT((out.q_d - params.q_mpb).norm(), 1e-12);
  EXPECT_FALSE(out.damped);
}

TEST(GroupOptim, AfterAgreementEveryRobotHoldsTheAgreedObjectPose) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  ObstacleSet<double> obstacles;
  const Vec3<double> elbow = s.poiWorld(0, s.q_ready, Poi::kElbow);
  ASSERT_EQ(obstacles.push(Obstacle<double>::point(elbow + Vec3<double>(0.1, 0.0, 0.15))),
            Status::kOk);
  const TeamRun run = runTeam(s, params, obstacles);
  const double before = (run.local[0].w_T_obj_d0.p - run.local[1].w_T_obj_d0.p).norm();
  EXPECT_GT(before, 0.01);
  for (int r = 0; r < 2; ++r) {
    const auto& g = run.group[std::size_t(r)];
    EXPECT_LT((g.w_T_obj.p - run.agreed.p).norm(), 1e-3);
    EXPECT_LT(rotationDistance(g.w_T_obj, run.agreed), 1e-3);
  }
  const double after = (run.group[0].w_T_obj.p - run.group[1].w_T_obj.p).norm();
  std::printf("object pose disagreement: local %.4f m, coordinated %.2e m\n", before, after);
}

TEST(GroupOptim, ThreeRobotsAroundOneObjectAgreeToo) {
  PaperScenario<> s(3);
  Params<double> params = paperParams<double>();
  ObstacleSet<double> obstacles;
  const Vec3<double> wrist = s.poiWorld(2, s.q_ready, Poi::kWrist);
  ASSERT_EQ(obstacles.push(Obstacle<double>::line(wrist + Vec3<double>(0.0, 0.12, 0.0),
                                                  Vec3<double>::UnitZ())),
            Status::kOk);
  const TeamRun run = runTeam(s, params, obstacles);
  double spread = 0.0;
  for (int r = 1; r < 3; ++r) {
    spread = std::max(spread,
                      (run.local[std::size_t(r)].w_T_obj_d0.p - run.local[0].w_T_obj_d0.p).norm());
  }
  EXPECT_GT(spread, 0.005);
  for (int r = 0; r < 3; ++r) {
    const auto& g = run.group[std::size_t(r)];
    EXPECT_LT((g.w_T_obj.p - run.agreed.p).norm(), 1e-3);
    EXPECT_LT(rotationDistance(g.w_T_obj, run.agreed), 1e-3);
  }
}

// One coordinated velocity step satisfies the constraint J qdot = xdot_d and
// the KKT conditions Gamma qdot - Theta - J^T lambda = 0 of Eq. (11), checked
// against an independent evaluation.
TEST(GroupOptim, TheVelocityStepSatisfiesTheConstraintAndKkt) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  params.T_itr = params.dt_itr;  // one step
  params.limit_margin = 1e-9;
  PlannerWorkspace<double> ws;
  std::mt19937 rng(8);
  int checked = 0;
  for (int n = 0; n < 200; ++n) {
    const JointVector<double> q = test::randomJoints(rng, 0.2);
    const RobotSetup<double>& robot = s.robots[0];
    KinematicsData<double> kin;
    forwardKinematics(kin, q);
    Jacobian<double> J;
    objectJacobian(kin, robot.ee_T_obj, J);
    if (test::smallestSingularValue(J) < 0.1) continue;
    ObstacleSet<double> obstacles;
    ASSERT_EQ(obstacles.push(Obstacle<double>::point(s.poiWorld(0, q, Poi::kElbow) +
                                                     Vec3<double>(0.05, 0.1, 0.0))),
              Status::kOk);
    Transform<double> agreed = robot.w_T_b * objectPose(kin, robot.ee_T_obj);
    agreed.p += Vec3<double>(0.02, -0.01, 0.015);
    agreed.R = expSO3(Vec3<double>(0.02, 0.01, -0.03)) * agreed.R;
    GroupResult<double> out;
    ASSERT_EQ(groupOptim(robot, params, ws, q, agreed, obstacles, out), Status::kOk);
    if (out.clamped) continue;
    const JointVector<double> qdot = (out.q_d - q) / params.dt_itr;
    const Transform<double> b_T_w = robot.w_T_b.inverse();
    const Vec6<double> xdot =
        params.K_trp * poseError(b_T_w * agreed, objectPose(kin, robot.ee_T_obj));
    EXPECT_LT((J * qdot - xdot).norm(), 1e-9);
    Eigen::Matrix<double, 7, 7> Gamma = params.W3;
    JointVector<double> Theta = params.W3 * params.K_mpb * (params.q_mpb - q);
    for (const Poi poi : {Poi::kGripper, Poi::kWrist, Poi::kElbow}) {
      LinearJacobian<double> Jv;
      poiLinearJacobian(kin, robot.ee_T_obj, poi, Jv);
      const Vec3<double> p = poiPosition(kin, robot.ee_T_obj, poi);
      const Vec3<double> d = p - obstacles.items[0].transformed(b_T_w).p;
      if (d.norm() < params.r_obs) {
        Gamma += Jv.transpose() * params.W_obs * Jv;
        Theta += Jv.transpose() * params.W_obs * params.K_obs * d;
      }
    }
    // lambda from the least-squares fit of J^T lambda = Gamma qdot - Theta.
    const JointVector<double> residual_force = Gamma * qdot - Theta;
    const Vec6<double> lambda = test::leastSquaresMultiplier(J, residual_force);
    EXPECT_LT((J.transpose() * lambda - residual_force).norm(), 1e-8);
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

TEST(GroupOptim, NearASingularityTheStepIsDampedAndFinite) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  PlannerWorkspace<double> ws;
  ObstacleSet<double> none;
  // Arm almost stretched (joint 4 at its upper limit): J_obj loses rank.
  JointVector<double> q;
  q << 0.0, 0.0, 0.0, -0.0698, 0.0, 0.0, 0.0;
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  Jacobian<double> J;
  objectJacobian(kin, s.robots[0].ee_T_obj, J);
  const double sigma = test::smallestSingularValue(J);
  ASSERT_LT(sigma, 0.05);
  Transform<double> agreed = s.robots[0].w_T_b * objectPose(kin, s.robots[0].ee_T_obj);
  agreed.p.z() += 0.3;  // asks for a motion the arm can hardly make
  GroupResult<double> out;
  ASSERT_EQ(groupOptim(s.robots[0], params, ws, q, agreed, none, out), Status::kOk);
  EXPECT_TRUE(out.damped);
  EXPECT_TRUE(out.q_d.allFinite());
  for (int i = 0; i < 7; ++i) {
    EXPECT_GE(out.q_d(i), PandaModel::kQMin[std::size_t(i)]);
    EXPECT_LE(out.q_d(i), PandaModel::kQMax[std::size_t(i)]);
  }
}

/// J_obj at a random configuration, the object 0.17 m ahead of the flange.
Jacobian<double> randomObjectJacobian(std::mt19937& rng) {
  Transform<double> grasp;
  grasp.p = Vec3<double>(0.17, 0.0, 0.0);
  KinematicsData<double> kin;
  forwardKinematics(kin, test::randomJoints(rng));
  Jacobian<double> J;
  objectJacobian(kin, grasp, J);
  return J;
}

TEST(GroupOptim, SigmaMinEstimateMatchesTheSvd) {
  std::mt19937 rng(4);
  double worst = 0.0;
  for (int n = 0; n < 300; ++n) {
    const Jacobian<double> J = randomObjectJacobian(rng);
    const double sigma = test::smallestSingularValue(J);
    Vec6<double> v;
    const Mat6<double> G = J * J.transpose();
    const double estimate = std::sqrt(detail::smallestEigenvalue(G, v, true));
    if (sigma < 0.1) worst = std::max(worst, std::abs(estimate - sigma));
    EXPECT_GE(estimate, sigma * (1 - 1e-9));  // a Rayleigh quotient never undershoots
  }
  EXPECT_LT(worst, 1e-6);  // exact where the damping rule needs it
}

/// The early exit's shortcut: eigenvaluesExceed(G, floor) is true exactly
/// where sigma_min(J)^2 > floor, against the SVD, at random configurations
/// with floors on both sides of sigma_min^2 (1e-9 relative margin: rounding).
TEST(GroupOptim, UndampedTestMatchesTheSvd) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> factor(0.5, 1.5);
  int above = 0;
  int below = 0;
  for (int n = 0; n < 300; ++n) {
    const Jacobian<double> J = randomObjectJacobian(rng);
    const double sigma = test::smallestSingularValue(J);
    const Mat6<double> G = J * J.transpose();
    const double floor = factor(rng) * sigma * sigma;
    if (std::abs(floor - sigma * sigma) < 1e-9 * G.trace()) continue;
    const bool exceeds = sigma * sigma > floor;
    EXPECT_EQ(detail::eigenvaluesExceed(G, floor), exceeds) << "sigma " << sigma;
    (exceeds ? above : below) += 1;
  }
  EXPECT_GT(above, 100);
  EXPECT_GT(below, 100);
}

TEST(GroupOptim, FloatAgreesWithDouble) {
  PaperScenario<double> sd;
  PaperScenario<float> sf;
  Params<double> pd = paperParams<double>();
  Params<float> pf = paperParams<float>();
  PlannerWorkspace<double> wd;
  PlannerWorkspace<float> wf;
  ObstacleSet<double> od;
  ObstacleSet<float> of;
  Transform<double> agreed = sd.w_T_obj;
  agreed.p += Vec3<double>(0.02, 0.0, -0.02);
  GroupResult<double> rd;
  GroupResult<float> rf;
  ASSERT_EQ(groupOptim(sd.robots[0], pd, wd, sd.q_ready, agreed, od, rd), Status::kOk);
  ASSERT_EQ(groupOptim(sf.robots[0], pf, wf, sf.q_ready, agreed.cast<float>(), of, rf),
            Status::kOk);
  const double diff = (rd.q_d - rf.q_d.cast<double>()).cwiseAbs().maxCoeff();
  std::printf("GroupOptim float vs double: max |dq| = %.3g rad\n", diff);
  EXPECT_LT(diff, 1e-3);
}

}  // namespace
}  // namespace coop
