// The exact Jacobian of GroupOptim's fixed-point residual
// F(q, lambda) = [Theta + J^T lambda; K_trp x~ - mu^2(q) lambda]
// (fast_group_solver.hpp's groupResidualJacobian, the polish's Newton matrix)
// against central differences of groupResidual itself: at random
// configurations with obstacles in the band of the group POIs (undamped),
// and near the stretched elbow where the damping rule is active (mu^2 > 0,
// so the derivative of sigma_min counts).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "coop/planner.hpp"
#include "coop/planner/fast_group_solver.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

constexpr int kDof = PandaModel::kDof;
constexpr int kSize = kDof + 6;
constexpr double kStep = 1e-6;
using Residual = Eigen::Matrix<double, kSize, 1>;
using KktMatrix = Eigen::Matrix<double, kSize, kSize>;

Params<double> smoothFast() {
  Params<double> p;
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.solver = Solver::kFast;
  return p;
}

Residual residualAt(const RobotSetup<double>& robot, const Params<double>& p,
                    PlannerWorkspace<double>& ws, const JointVector<double>& q,
                    const Vec6<double>& lambda, const Transform<double>& b_T_obj_d, double& mu2) {
  Residual F;
  int switches = 0;
  mu2 = detail::groupResidual(robot, p, p, ws, q, lambda, b_T_obj_d, switches, F);
  return F;
}

/// [A J^T; B -mu^2 I] from groupResidualJacobian's blocks at the point ws holds.
KktMatrix kktMatrix(const Params<double>& pe, const Params<double>& p, PlannerWorkspace<double>& ws,
                    const JointVector<double>& q, const Vec6<double>& lambda, double mu2,
                    const Transform<double>& b_T_obj_d) {
  JointMatrix<double> A;
  Jacobian<double> B;
  detail::groupResidualJacobian(pe, p, ws, q, lambda, mu2, b_T_obj_d, A, B);
  KktMatrix K;
  K << A, ws.J_obj.transpose(), B, -mu2 * Mat6<double>::Identity();
  return K;
}

/// max |analytic - central difference| / (1 + max |K|), and mu^2 at (q, lambda).
double relativeError(const RobotSetup<double>& robot, const ObstacleSet<double>& obstacles,
                     const JointVector<double>& q, const Vec6<double>& lambda,
                     const Transform<double>& b_T_obj_d, double& mu2) {
  const Params<double> p = smoothFast();
  const Params<double> pe = detail::gainWeightedParams(p);
  PlannerWorkspace<double> ws;
  detail::prepare(p, robot, obstacles, ws);
  KktMatrix fd;
  double scratch = 0.0;
  for (int i = 0; i < kSize; ++i) {
    JointVector<double> qp = q;
    JointVector<double> qm = q;
    Vec6<double> lp = lambda;
    Vec6<double> lm = lambda;
    if (i < kDof) {
      qp(i) += kStep;
      qm(i) -= kStep;
    } else {
      lp(i - kDof) += kStep;
      lm(i - kDof) -= kStep;
    }
    fd.col(i) = (residualAt(robot, p, ws, qp, lp, b_T_obj_d, scratch) -
                 residualAt(robot, p, ws, qm, lm, b_T_obj_d, scratch)) /
                (2 * kStep);
  }
  (void)residualAt(robot, p, ws, q, lambda, b_T_obj_d, mu2);
  const KktMatrix K = kktMatrix(pe, p, ws, q, lambda, mu2, b_T_obj_d);
  return (K - fd).cwiseAbs().maxCoeff() / (1.0 + K.cwiseAbs().maxCoeff());
}

Vec6<double> randomLambda(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vec6<double> lambda;
  for (int k = 0; k < 6; ++k) lambda(k) = normal(rng);
  return lambda;
}

TEST(GroupResidualJacobian, MatchesCentralDifferencesWithObstaclesInTheBand) {
  test::PaperScenario<> s;
  const Params<double> p = smoothFast();
  std::mt19937 rng(31);
  std::normal_distribution<double> normal(0.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 30; ++n) {
    const JointVector<double> q = test::randomJoints(rng, 0.15);
    const RobotSetup<double>& robot = s.robots[std::size_t(n % 2)];
    KinematicsData<double> kin;
    forwardKinematics(kin, q);
    // A point or a line in the band of the wrist and of the elbow.
    ObstacleSet<double> obstacles;
    for (const Poi poi : {Poi::kWrist, Poi::kElbow}) {
      Vec3<double> dir(normal(rng), normal(rng), normal(rng));
      dir.normalize();
      const Vec3<double> at = robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, poi)) +
                              (p.r_obs - 0.4 * p.obstacle_band) * dir;
      const Vec3<double> along =
          dir.cross(Vec3<double>(normal(rng), normal(rng), 1.0)).normalized();
      ASSERT_EQ(obstacles.push(n % 2 == 0 ? Obstacle<double>::point(at)
                                          : Obstacle<double>::line(at, along)),
                Status::kOk);
    }
    // The agreed pose 5 cm and 0.1 rad away: x~ and its log map are non-zero.
    Transform<double> b_T_obj_d = objectPose(kin, robot.ee_T_obj);
    b_T_obj_d.p += Vec3<double>(0.03, -0.04, 0.0);
    b_T_obj_d.R = b_T_obj_d.R * Eigen::AngleAxisd(0.1, Vec3<double>::UnitZ()).toRotationMatrix();
    double mu2 = 0.0;
    const double e = relativeError(robot, obstacles, q, randomLambda(rng), b_T_obj_d, mu2);
    EXPECT_LT(e, 1e-7) << "configuration " << n << ", mu^2 " << mu2;
    worst = std::max(worst, e);
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST(GroupResidualJacobian, MatchesCentralDifferencesWhereTheDampingIsActive) {
  test::PaperScenario<> s;
  const RobotSetup<double>& robot = s.robots[0];
  const ObstacleSet<double> none;
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  int damped = 0;
  for (int n = 0; n < 20; ++n) {
    // The elbow almost straight (joint 4 near its upper limit): sigma_min of
    // J_obj below damping_sigma.
    JointVector<double> q;
    q << jitter(rng), 0.3 + jitter(rng), jitter(rng), -0.2 + jitter(rng), jitter(rng),
        1.0 + jitter(rng), 0.785;
    KinematicsData<double> kin;
    forwardKinematics(kin, q);
    Transform<double> b_T_obj_d = objectPose(kin, robot.ee_T_obj);
    b_T_obj_d.p.x() += 0.05;
    double mu2 = 0.0;
    const double e = relativeError(robot, none, q, randomLambda(rng), b_T_obj_d, mu2);
    EXPECT_LT(e, 1e-7) << "configuration " << n << ", mu^2 " << mu2;
    damped += mu2 > 0.0 ? 1 : 0;
  }
  EXPECT_EQ(damped, 20);  // every one of them damped, so dmu^2/dq is checked
}

/// kktNewtonStep's Schur-complement solve against a dense solve of the
/// assembled matrix, damped and undamped: K delta = -F to rounding.
TEST(GroupResidualJacobian, TheNewtonStepSolvesTheFullSystem) {
  test::PaperScenario<> s;
  const RobotSetup<double>& robot = s.robots[0];
  const Params<double> p = smoothFast();
  const Params<double> pe = detail::gainWeightedParams(p);
  const ObstacleSet<double> none;
  std::mt19937 rng(41);
  int damped = 0;
  for (int n = 0; n < 20; ++n) {
    // Even n: a random pose (undamped); odd n: the elbow almost straight.
    JointVector<double> q = test::randomJoints(rng, 0.3);
    if (n % 2 == 1) q << 0.0, 0.3, 0.0, -0.2, 0.0, 1.0, 0.785;
    KinematicsData<double> kin;
    forwardKinematics(kin, q);
    Transform<double> b_T_obj_d = objectPose(kin, robot.ee_T_obj);
    b_T_obj_d.p.x() += 0.05;
    PlannerWorkspace<double> ws;
    detail::prepare(p, robot, none, ws);
    double mu2 = 0.0;
    const Vec6<double> lambda = randomLambda(rng);
    const Residual F = residualAt(robot, p, ws, q, lambda, b_T_obj_d, mu2);
    const KktMatrix K = kktMatrix(pe, p, ws, q, lambda, mu2, b_T_obj_d);
    JointMatrix<double> A;
    Jacobian<double> B;
    detail::groupResidualJacobian(pe, p, ws, q, lambda, mu2, b_T_obj_d, A, B);
    const Residual delta = detail::kktNewtonStep<double, PandaModel>(A, B, ws.J_obj, mu2, F);
    const Residual dense = K.partialPivLu().solve(-F);
    EXPECT_LT((K * delta + F).norm(), 1e-9 * (1.0 + K.norm() * delta.norm() + F.norm()))
        << "configuration " << n << ", mu^2 " << mu2;
    EXPECT_LT((delta - dense).norm(), 1e-8 * (1.0 + dense.norm())) << "configuration " << n;
    damped += mu2 > 0.0 ? 1 : 0;
  }
  // Both kinds checked: the 10 stretched ones are damped, 4 of the random
  // ones too (measured), the other 6 are not.
  EXPECT_GE(damped, 10);
  EXPECT_LE(damped, 17);
}

}  // namespace
}  // namespace coop
