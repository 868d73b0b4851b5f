#include <gtest/gtest.h>

#include <random>

#include "coop/planner.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

using test::PaperScenario;

TEST(LocalOptim, AtTheReadyPoseWithTheGoalReachedAndNoObstacleStaysAtQmpb) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  PlannerWorkspace<double> ws;
  ObstacleSet<double> none;
  for (int r = 0; r < 2; ++r) {
    LocalResult<double> out;
    ASSERT_EQ(localOptim(s.robots[std::size_t(r)], params, ws, s.q_ready, s.w_T_obj, none, out),
              Status::kOk);
    EXPECT_LT((out.q_d0 - params.q_mpb).norm(), 1e-12);
    EXPECT_LT((out.w_T_obj_d0.p - s.w_T_obj.p).norm(), 1e-12);
    EXPECT_EQ(out.convergence.steps, 500);
    EXPECT_FALSE(out.limit_active);
  }
}

// The velocity step of Eq. (9)-(10) makes the gradient of g0 vanish:
// dg0/dqdot = J^T W1 (J qdot - xdot) + sum J_v^T W2 (J_v qdot - v) + W3 (qdot - qdot_mpb) = 0,
// checked here for one step against an independent evaluation of every term.
// `params`: the weights and gains to check with (T_itr and limit_margin are set here).
void expectTheVelocityStepZeroesTheGradientOfG0(Params<double> params) {
  PaperScenario<> s;
  params.T_itr = params.dt_itr;  // exactly one step: q_d0 = q + qdot * dt
  params.limit_margin = 1e-9;    // keep the (beyond-paper) limit term out of the check
  std::mt19937 rng(3);
  PlannerWorkspace<double> ws;
  int checked = 0;
  for (int n = 0; n < 200; ++n) {
    const JointVector<double> q = test::randomJoints(rng, 0.2);
    ObstacleSet<double> obstacles;
    const Vec3<double> near = s.poiWorld(0, q, Poi::kWrist);
    ASSERT_EQ(obstacles.push(Obstacle<double>::point(near + Vec3<double>(0.05, -0.1, 0.08))),
              Status::kOk);
    ASSERT_EQ(obstacles.push(Obstacle<double>::line(
                  s.poiWorld(0, q, Poi::kElbow) + Vec3<double>(0.1, 0, 0), Vec3<double>::UnitY())),
              Status::kOk);
    Transform<double> goal = s.w_T_obj;
    goal.p += Vec3<double>(0.05, 0.02, -0.03);
    LocalResult<double> out;
    ASSERT_EQ(localOptim(s.robots[0], params, ws, q, goal, obstacles, out), Status::kOk);
    if (out.clamped) continue;
    const JointVector<double> qdot = (out.q_d0 - q) / params.dt_itr;

    KinematicsData<double> kin;
    forwardKinematics(kin, q);
    const RobotSetup<double>& robot = s.robots[0];
    const Transform<double> b_T_w = robot.w_T_b.inverse();
    Jacobian<double> J;
    objectJacobian(kin, robot.ee_T_obj, J);
    const Vec6<double> xdot =
        params.K_trp * poseError(b_T_w * goal, objectPose(kin, robot.ee_T_obj));
    JointVector<double> grad = J.transpose() * params.W1 * (J * qdot - xdot);
    for (const Poi poi : kAllPois) {
      LinearJacobian<double> Jv;
      poiLinearJacobian(kin, robot.ee_T_obj, poi, Jv);
      const Vec3<double> p = poiPosition(kin, robot.ee_T_obj, poi);
      for (std::size_t o = 0; o < obstacles.size; ++o) {
        const Obstacle<double> ob = obstacles.items[o].transformed(b_T_w);
        const Vec3<double> d = p - ob.closestPoint(p);
        if (d.norm() < params.r_obs) {
          grad += Jv.transpose() * params.W_obs * (Jv * qdot - params.K_obs * d);
        }
      }
    }
    grad += params.W3 * (qdot - params.K_mpb * (params.q_mpb - q));
    EXPECT_LT(grad.norm(), 1e-9 * std::max(1.0, qdot.norm()));
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(LocalOptim, TheVelocityStepZeroesTheGradientOfG0) {
  expectTheVelocityStepZeroesTheGradientOfG0(paperParams<double>());
}

// Full (non-diagonal) weights and gains take the planner's general paths
// (triangular whitening, the second obstacle moment, dense joint-space terms)
// instead of the diagonal shortcuts the paper's scalars allow.
TEST(LocalOptim, TheVelocityStepZeroesTheGradientOfG0WithFullMatrices) {
  Params<double> params = paperParams<double>();
  Eigen::Matrix<double, 6, 6> B6 = Eigen::Matrix<double, 6, 6>::Identity();
  B6(1, 0) = 0.3;
  B6(4, 2) = -0.2;
  B6(5, 3) = 0.1;
  params.W1 = B6 * B6.transpose();
  params.K_trp = 3.0 * Eigen::Matrix<double, 6, 6>::Identity() + 0.2 * (B6 + B6.transpose());
  Mat3<double> B3 = Mat3<double>::Identity();
  B3(1, 0) = 0.4;
  B3(2, 1) = -0.3;
  params.W_obs = 30.0 * B3 * B3.transpose();
  params.K_obs = 2.0 * Mat3<double>::Identity() + 0.3 * (B3 - B3.transpose());
  Eigen::Matrix<double, 7, 7> B7 = Eigen::Matrix<double, 7, 7>::Identity();
  B7(3, 1) = 0.5;
  B7(6, 0) = -0.3;
  B7(5, 4) = 0.2;
  params.W3 = 0.2 * B7 * B7.transpose();
  params.K_mpb = Eigen::Matrix<double, 7, 7>::Identity() + 0.2 * B7.transpose();
  expectTheVelocityStepZeroesTheGradientOfG0(params);
}

TEST(LocalOptim, ReachesAMovedGoalAndItsCostsAreNonNegative) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  PlannerWorkspace<double> ws;
  ObstacleSet<double> none;
  Transform<double> goal = s.w_T_obj;
  goal.p += Vec3<double>(0.03, 0.0, 0.04);
  LocalResult<double> out;
  ASSERT_EQ(localOptim(s.robots[0], params, ws, s.q_ready, goal, none, out), Status::kOk);
  // W3 pulls towards q_mpb, so the optimum is a compromise between the start
  // (5 cm from the goal) and the goal: the object moves well towards it.
  const double start = (s.w_T_obj.p - goal.p).norm();
  const double left = (out.w_T_obj_d0.p - goal.p).norm();
  std::printf("transport: %.4f m from the goal at the start, %.4f m at the optimum\n", start, left);
  EXPECT_LT(left, 0.7 * start);
  EXPECT_GT(out.cost.trp, 0.0);
  EXPECT_GT(out.cost.mpb, 0.0);
  EXPECT_EQ(out.cost.obs, 0.0);
  EXPECT_LT(out.convergence.last_qdot, 1e-3);
}

TEST(LocalOptim, AnObstacleNearOneRobotPushesItsProposalAway) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  PlannerWorkspace<double> ws;
  ObstacleSet<double> obstacles;
  const Vec3<double> elbow = s.poiWorld(0, s.q_ready, Poi::kElbow);
  ASSERT_EQ(obstacles.push(Obstacle<double>::point(elbow + Vec3<double>(0.1, 0.0, 0.15))),
            Status::kOk);
  LocalResult<double> r0;
  LocalResult<double> r1;
  ASSERT_EQ(localOptim(s.robots[0], params, ws, s.q_ready, s.w_T_obj, obstacles, r0), Status::kOk);
  ASSERT_EQ(localOptim(s.robots[1], params, ws, s.q_ready, s.w_T_obj, obstacles, r1), Status::kOk);
  const double disagreement = (r0.w_T_obj_d0.p - r1.w_T_obj_d0.p).norm();
  RecordProperty("proposal_disagreement_m", std::to_string(disagreement));
  EXPECT_GT(disagreement, 0.01);  // centimetres apart
  EXPECT_GT(r0.cost.obs, 0.0);
  EXPECT_EQ(r1.cost.obs, 0.0);  // robot 2 is far from it
}

TEST(LocalOptim, FloatAgreesWithDouble) {
  PaperScenario<double> sd;
  PaperScenario<float> sf;
  Params<double> pd = paperParams<double>();
  Params<float> pf = paperParams<float>();
  pd.obstacle_law = ObstacleLaw::kSmooth;  // no weight switch that rounding could flip
  pf.obstacle_law = ObstacleLaw::kSmooth;
  PlannerWorkspace<double> wd;
  PlannerWorkspace<float> wf;
  ObstacleSet<double> od;
  ObstacleSet<float> of;
  const Vec3<double> wrist = sd.poiWorld(0, sd.q_ready, Poi::kWrist);
  ASSERT_EQ(od.push(Obstacle<double>::point(wrist + Vec3<double>(0.05, 0.0, 0.1))), Status::kOk);
  ASSERT_EQ(of.push(Obstacle<float>::point((wrist + Vec3<double>(0.05, 0.0, 0.1)).cast<float>())),
            Status::kOk);
  LocalResult<double> rd;
  LocalResult<float> rf;
  ASSERT_EQ(localOptim(sd.robots[0], pd, wd, sd.q_ready, sd.w_T_obj, od, rd), Status::kOk);
  ASSERT_EQ(localOptim(sf.robots[0], pf, wf, sf.q_ready, sf.w_T_obj, of, rf), Status::kOk);
  const double diff = (rd.q_d0 - rf.q_d0.cast<double>()).cwiseAbs().maxCoeff();
  RecordProperty("float_double_max_joint_difference_rad", std::to_string(diff));
  std::printf("LocalOptim float vs double: max |dq| = %.3g rad\n", diff);
  EXPECT_LT(diff, 1e-3);
}

TEST(LocalOptim, CoarsePresetLandsNearTheDefault) {
  PaperScenario<> s;
  const Params<double> fine = paperParams<double>();
  const Params<double> coarse = coarseStepParams<double>();
  PlannerWorkspace<double> ws;
  ObstacleSet<double> none;
  Transform<double> goal = s.w_T_obj;
  goal.p += Vec3<double>(0.02, 0.0, 0.03);
  LocalResult<double> a;
  LocalResult<double> b;
  ASSERT_EQ(localOptim(s.robots[0], fine, ws, s.q_ready, goal, none, a), Status::kOk);
  ASSERT_EQ(localOptim(s.robots[0], coarse, ws, s.q_ready, goal, none, b), Status::kOk);
  EXPECT_EQ(b.convergence.steps, 100);
  const double diff = (a.q_d0 - b.q_d0).cwiseAbs().maxCoeff();
  std::printf("coarse preset (100 x 0.05 s) vs default (500 x 0.01 s): max |dq| = %.3g rad\n",
              diff);
  EXPECT_LT(diff, 5e-3);
}

TEST(LocalOptim, RandomStartsNearTheLimitsGiveReferencesInsideThem) {
  PaperScenario<> s;
  Params<double> params = paperParams<double>();
  PlannerWorkspace<double> ws;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int limit_reports = 0;
  for (int n = 0; n < 60; ++n) {
    JointVector<double> q = test::randomJoints(rng);
    // Push a few joints onto (or slightly past, within tolerance) a limit.
    for (int i = 0; i < 7; ++i) {
      const auto k = std::size_t(i);
      const double x = u(rng);
      if (x < 0.25) q(i) = PandaModel::kQMin[k] + 0.004 * (u(rng) - 0.5);
      if (x > 0.75) q(i) = PandaModel::kQMax[k] + 0.004 * (u(rng) - 0.5);
    }
    ObstacleSet<double> obstacles;
    ASSERT_EQ(obstacles.push(Obstacle<double>::point(s.poiWorld(0, q, Poi::kGripper) +
                                                     Vec3<double>(0.05, 0.05, 0.0))),
              Status::kOk);
    LocalResult<double> out;
    ASSERT_EQ(localOptim(s.robots[0], params, ws, q, s.w_T_obj, obstacles, out), Status::kOk);
    for (int i = 0; i < 7; ++i) {
      EXPECT_GE(out.q_d0(i), PandaModel::kQMin[std::size_t(i)]);
      EXPECT_LE(out.q_d0(i), PandaModel::kQMax[std::size_t(i)]);
    }
    EXPECT_TRUE(out.q_d0.allFinite());
    limit_reports += out.limit_active ? 1 : 0;
  }
  EXPECT_GT(limit_reports, 30);  // starts on a limit are reported
}

}  // namespace
}  // namespace coop
