// The exact Jacobian of b (Eq. 10) and of Theta (Eq. 13), potential_hessian.hpp,
// against central differences of the planner's own b and Theta, with the fast
// solver's gain-weighted parameters: at random configurations, with point and
// line obstacles near every POI (inside the full-weight core, inside the band,
// just inside and outside both band edges) and near the joint limits.
#include <gtest/gtest.h>

#include <random>

#include "coop/planner.hpp"
#include "coop/planner/potential_hessian.hpp"
#include "support/paper_scenario.hpp"
#include "support/random_joints.hpp"

namespace coop {
namespace {

constexpr int kDof = PandaModel::kDof;
constexpr double kStep = 1e-6;
using MatJ = JointMatrix<double>;

Params<double> weighted() {
  Params<double> p;
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.solver = Solver::kFast;
  return detail::gainWeightedParams(p);
}

/// b of LocalOptim (local = true) or Theta of GroupOptim at q.
JointVector<double> rightHandSide(const RobotSetup<double>& robot, const Params<double>& p,
                                  PlannerWorkspace<double>& ws, const JointVector<double>& q,
                                  const Transform<double>& b_T_goal, bool local) {
  int switches = 0;
  if (local) {
    (void)detail::localSystem(robot, p, ws, q, b_T_goal, switches);
  } else {
    (void)detail::groupSystem(robot, p, p, ws, q, b_T_goal, switches);
  }
  return ws.b;
}

/// max |analytic - central difference| / (1 + max |H|).
double relativeError(const RobotSetup<double>& robot, const Params<double>& p,
                     const ObstacleSet<double>& obstacles, const JointVector<double>& q,
                     const Transform<double>& b_T_goal, bool local) {
  PlannerWorkspace<double> ws;
  detail::prepare(p, robot, obstacles, ws);
  MatJ fd;
  for (int i = 0; i < kDof; ++i) {
    JointVector<double> qp = q;
    JointVector<double> qm = q;
    qp(i) += kStep;
    qm(i) -= kStep;
    fd.col(i) = -(rightHandSide(robot, p, ws, qp, b_T_goal, local) -
                  rightHandSide(robot, p, ws, qm, b_T_goal, local)) /
                (2 * kStep);
  }
  (void)rightHandSide(robot, p, ws, q, b_T_goal, local);
  MatJ H;
  if (local) {
    detail::localHessian(p, ws, q, H);
  } else {
    detail::groupHessian(p, ws, q, H);
  }
  return (H - fd).cwiseAbs().maxCoeff() / (1.0 + H.cwiseAbs().maxCoeff());
}

/// An obstacle at distance `r` from the POI's position at q (base frame),
/// in a random direction; a line through that point perpendicular to it.
Obstacle<double> obstacleAt(const RobotSetup<double>& robot, const JointVector<double>& q, Poi poi,
                            double r, bool line, std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  const Vec3<double> x = robot.w_T_b.act(poiPosition(kin, robot.ee_T_obj, poi));
  Vec3<double> n(normal(rng), normal(rng), normal(rng));
  n.normalize();
  const Vec3<double> at = x + r * n;
  if (!line) return Obstacle<double>::point(at);
  Vec3<double> dir = n.cross(Vec3<double>(normal(rng), normal(rng), normal(rng)));
  dir.normalize();
  return Obstacle<double>::line(at + 0.3 * dir, dir);
}

class PotentialHessian : public ::testing::TestWithParam<bool> {};

TEST_P(PotentialHessian, MatchesCentralDifferencesNearEveryPoiAndAtTheBandEdges) {
  const bool local = GetParam();
  test::PaperScenario<> s;
  const Params<double> p = weighted();
  const double r_obs = p.r_obs;
  const double band = p.obstacle_band;
  // Core, band middle, both sides of both band edges (1e-4 m: the central
  // difference straddles no edge), and outside.
  const double radii[] = {
      0.1, r_obs - band - 1e-4, r_obs - band + 1e-4, r_obs - 0.5 * band, r_obs - 1e-4, r_obs + 1e-4,
      0.4};
  std::mt19937 rng(17);
  const int first = local ? 0 : kGroupFirstPoi;
  double worst = 0.0;
  int cases = 0;
  for (int n = 0; n < 10; ++n) {
    const JointVector<double> q = test::randomJoints(rng, 0.15);  // away from the limit ramps
    const RobotSetup<double>& robot = s.robots[std::size_t(n % 2)];
    const Transform<double> b_T_goal = robot.w_T_b.inverse() * s.w_T_obj;
    for (int j = first; j < kPoiCount; ++j) {
      for (const double r : radii) {
        for (const bool line : {false, true}) {
          ObstacleSet<double> obstacles;
          ASSERT_EQ(obstacles.push(obstacleAt(robot, q, kAllPois[std::size_t(j)], r, line, rng)),
                    Status::kOk);
          // A second obstacle in the band of another POI: sums over slots.
          ASSERT_EQ(obstacles.push(obstacleAt(robot, q, kAllPois[std::size_t((j + 1) % kPoiCount)],
                                              r_obs - 0.3 * band, !line, rng)),
                    Status::kOk);
          const double e = relativeError(robot, p, obstacles, q, b_T_goal, local);
          EXPECT_LT(e, 1e-7) << "POI " << j << " r " << r << (line ? " line" : " point");
          worst = std::max(worst, e);
          ++cases;
        }
      }
    }
  }
  EXPECT_GT(cases, 100);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

TEST_P(PotentialHessian, MatchesCentralDifferencesInsideTheLimitMargins) {
  const bool local = GetParam();
  test::PaperScenario<> s;
  const Params<double> p = weighted();
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> depth(0.0, 1.3);  // to past the margin's depth
  const ObstacleSet<double> none;
  for (int n = 0; n < 40; ++n) {
    JointVector<double> q = test::randomJoints(rng, 0.2);
    const int i = n % kDof;
    const auto k = static_cast<std::size_t>(i);
    const double d = depth(rng) * p.limit_margin;
    q(i) = n % 2 == 0 ? PandaModel::kQMin[k] + p.limit_margin - d
                      : PandaModel::kQMax[k] - p.limit_margin + d;
    q(i) = std::clamp(q(i), PandaModel::kQMin[k] + 2 * kStep, PandaModel::kQMax[k] - 2 * kStep);
    const RobotSetup<double>& robot = s.robots[std::size_t(n % 2)];
    EXPECT_LT(relativeError(robot, p, none, q, robot.w_T_b.inverse() * s.w_T_obj, local), 1e-7)
        << "joint " << i << " depth " << d;
  }
}

TEST(PotentialHessian, IsSymmetricWhereBIsTheGradientOfP) {
  // With the gain-weighted parameters b = -grad P, so -db/dq is a Hessian.
  test::PaperScenario<> s;
  const Params<double> p = weighted();
  std::mt19937 rng(29);
  for (int n = 0; n < 20; ++n) {
    const JointVector<double> q = test::randomJoints(rng, 0.05);
    const RobotSetup<double>& robot = s.robots[std::size_t(n % 2)];
    ObstacleSet<double> obstacles;
    ASSERT_EQ(obstacles.push(obstacleAt(robot, q, Poi::kWrist, 0.27, n % 3 == 0, rng)),
              Status::kOk);
    PlannerWorkspace<double> ws;
    detail::prepare(p, robot, obstacles, ws);
    const Transform<double> b_T_goal = robot.w_T_b.inverse() * s.w_T_obj;
    (void)rightHandSide(robot, p, ws, q, b_T_goal, true);
    MatJ H;
    detail::localHessian(p, ws, q, H);
    EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-10 * (1 + H.cwiseAbs().maxCoeff()));
  }
}

/// GroupOptim's curvature along one direction (groupCurvature) is the full
/// Lagrangian Hessian contracted with it: dq^T (H - C(lambda)) dq, H from
/// groupHessian and C from contractedJacobianDerivative at the object. Both
/// the fixed work and the early exit's (which skips POIs out of reach), with
/// obstacles at every POI and radius of the band test and joints inside the
/// limit margins.
TEST(GroupCurvature, IsTheHessianContractedWithTheDirection) {
  test::PaperScenario<> s;
  const double r_obs = weighted().r_obs;
  const double band = weighted().obstacle_band;
  const double radii[] = {0.1, r_obs - band + 1e-4, r_obs - 0.5 * band, r_obs - 1e-4, 0.4};
  std::mt19937 rng(31);
  std::normal_distribution<double> normal(0.0, 1.0);
  double worst = 0.0;
  int cases = 0;
  for (const bool early_exit : {false, true}) {
    Params<double> p = weighted();
    p.early_exit_qdot = early_exit ? 1e-7 : 0.0;
    for (int n = 0; n < 12; ++n) {
      // Every third one with a joint inside its limit margin.
      const JointVector<double> q = test::randomJoints(rng, n % 3 == 0 ? 0.0 : 0.15);
      const RobotSetup<double>& robot = s.robots[std::size_t(n % 2)];
      for (int j = kGroupFirstPoi; j < kPoiCount; ++j) {
        for (const double r : radii) {
          ObstacleSet<double> obstacles;
          ASSERT_EQ(
              obstacles.push(obstacleAt(robot, q, kAllPois[std::size_t(j)], r, n % 2 == 0, rng)),
              Status::kOk);
          PlannerWorkspace<double> ws;
          detail::prepare(p, robot, obstacles, ws);
          ASSERT_EQ(ws.fixed_work, !early_exit);
          (void)rightHandSide(robot, p, ws, q, robot.w_T_b.inverse() * s.w_T_obj, false);
          Vec6<double> lambda;
          JointVector<double> dq;
          for (int k = 0; k < 6; ++k) lambda(k) = normal(rng);
          for (int k = 0; k < kDof; ++k) dq(k) = normal(rng);
          MatJ H;
          detail::groupHessian(p, ws, q, H);
          MatJ C;
          contractedJacobianDerivative(ws.kin, kDof, ws.b_T_obj.p, Vec3<double>(lambda.head<3>()),
                                       Vec3<double>(lambda.tail<3>()), C);
          const double expected = dq.dot((H - C) * dq);
          const double got = detail::groupCurvature(p, ws, q, lambda, dq);
          const double e =
              std::abs(got - expected) / (1.0 + dq.squaredNorm() * (H - C).cwiseAbs().maxCoeff());
          EXPECT_LT(e, 1e-13) << "POI " << j << " r " << r << " early exit " << early_exit;
          worst = std::max(worst, e);
          ++cases;
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 12 * 3 * 5);
  RecordProperty("worst_relative_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(LocalAndGroup, PotentialHessian, ::testing::Bool(),
                         [](const auto& suite_param) {
                           return suite_param.param ? "Local" : "Group";
                         });

}  // namespace
}  // namespace coop
