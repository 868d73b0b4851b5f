// The fast solver (params.solver = kFast) reaches the stationary point of the
// Euler loops: b = 0 of Eq. (10) for LocalOptim, the KKT conditions of Eq. (11)
// at zero velocity for GroupOptim, within its iteration cap, on the paper's
// set-up with one obstacle near a point of interest; with early exit, to
// within the peers' accuracy of that point.
#include <gtest/gtest.h>

#include <cmath>

#include "coop/planner.hpp"
#include "support/paper_scenario.hpp"

namespace coop {
namespace {

using test::PaperScenario;

struct Case {
  const char* name;
  int robot;  ///< the robot whose POI the obstacle is near
  Poi poi;
  Vec3<double> offset;
};

const Case kCases[] = {
    {"elbow r1 +(0.10,0,0.15)", 0, Poi::kElbow, {0.10, 0.0, 0.15}},
    {"elbow r1 +(0,0.2,0.1)", 0, Poi::kElbow, {0.0, 0.2, 0.1}},
    {"wrist r1 +(0.05,0,0.10)", 0, Poi::kWrist, {0.05, 0.0, 0.10}},
    {"wrist r2 +(0,-0.25,0)", 1, Poi::kWrist, {0.0, -0.25, 0.0}},
    {"gripper r1 +(0,0.2,0.1)", 0, Poi::kGripper, {0.0, 0.2, 0.1}},
    {"gripper r2 +(0,0,0.25)", 1, Poi::kGripper, {0.0, 0.0, 0.25}},
};

Params<double> smoothParams(Solver solver, double horizon = 5.0) {
  Params<double> p;
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.solver = solver;
  p.T_itr = horizon;
  return p;
}

ObstacleSet<double> obstacleFor(const PaperScenario<>& s, const Case& c) {
  ObstacleSet<double> set;
  EXPECT_EQ(set.push(Obstacle<double>::point(s.poiWorld(c.robot, s.q_ready, c.poi) + c.offset)),
            Status::kOk);
  return set;
}

/// |b| of Eq. (10) at q, with the original parameters.
double localResidual(const RobotSetup<double>& robot, const Params<double>& p,
                     const ObstacleSet<double>& obstacles, const Transform<double>& w_T_goal,
                     const JointVector<double>& q) {
  PlannerWorkspace<double> ws;
  detail::prepare(p, robot, obstacles, ws);
  int switches = 0;
  detail::localSystem(robot, p, ws, q, robot.w_T_b.inverse() * w_T_goal, switches);
  return ws.b.norm();
}

/// P of the gripper, wrist, elbow, manipulability and limit terms (GroupOptim).
double groupPotential(const RobotSetup<double>& robot, const Params<double>& p,
                      const ObstacleSet<double>& obstacles, const JointVector<double>& q) {
  PlannerWorkspace<double> ws;
  const Params<double> pe = detail::gainWeightedParams(p);
  detail::prepare(pe, robot, obstacles, ws);
  return detail::potential(robot, pe, ws, q, Transform<double>(), kGroupFirstPoi, false);
}

/// The start moved onto the agreement's constraint (the solver's first iterate).
JointVector<double> projectedStart(const RobotSetup<double>& robot, const Params<double>& p,
                                   const ObstacleSet<double>& obstacles,
                                   const Transform<double>& w_T_obj_d, JointVector<double> q) {
  PlannerWorkspace<double> ws;
  detail::prepare(p, robot, obstacles, ws);
  (void)detail::restoreConstraint(robot, ws, robot.w_T_b.inverse() * w_T_obj_d,
                                  detail::kFastGroupProjections, q);
  return q;
}

double localPotential(const RobotSetup<double>& robot, const Params<double>& p,
                      const ObstacleSet<double>& obstacles, const Transform<double>& w_T_goal,
                      const JointVector<double>& q) {
  PlannerWorkspace<double> ws;
  const Params<double> pe = detail::gainWeightedParams(p);
  detail::prepare(pe, robot, obstacles, ws);
  return detail::potential(robot, pe, ws, q, robot.w_T_b.inverse() * w_T_goal, 0, true);
}

/// KKT residual of Eq. (11) at zero velocity, independent of the solver's
/// multiplier: |Theta - J^T (J J^T)^-1 J Theta| + |K_trp x~| (no damping here).
double groupResidual(const RobotSetup<double>& robot, const Params<double>& p,
                     const ObstacleSet<double>& obstacles, const Transform<double>& w_T_obj_d,
                     const JointVector<double>& q) {
  PlannerWorkspace<double> ws;
  detail::prepare(p, robot, obstacles, ws);
  Eigen::Matrix<double, 13, 1> F;
  const Vec6<double> zero = Vec6<double>::Zero();
  int switches = 0;
  const double mu2 = detail::groupResidual(robot, p, p, ws, q, zero,
                                           robot.w_T_b.inverse() * w_T_obj_d, switches, F);
  EXPECT_EQ(mu2, 0.0);
  const Jacobian<double> J = ws.J_obj;
  const JointVector<double> theta = ws.b;
  const Vec6<double> lambda = -(J * J.transpose()).ldlt().solve(J * theta);
  return (theta + J.transpose() * lambda).norm() + ws.xdot.norm();
}

TEST(FastSolver, LocalOptimReachesBEqualsZeroBelowTheStartPotentialAndMatchesTheLongEulerRun) {
  PaperScenario<> s;
  const Params<double> fast = smoothParams(Solver::kFast);
  const Params<double> euler50 = smoothParams(Solver::kEuler, 50.0);
  PlannerWorkspace<double> ws;
  int compared = 0;
  for (const Case& c : kCases) {
    const ObstacleSet<double> obstacles = obstacleFor(s, c);
    for (int r = 0; r < 2; ++r) {
      SCOPED_TRACE(std::string(c.name) + " robot " + std::to_string(r + 1));
      const RobotSetup<double>& robot = s.robots[std::size_t(r)];
      LocalResult<double> f;
      LocalResult<double> e;
      ASSERT_EQ(localOptim(robot, fast, ws, s.q_ready, s.w_T_obj, obstacles, f), Status::kOk);
      ASSERT_EQ(localOptim(robot, euler50, ws, s.q_ready, s.w_T_obj, obstacles, e), Status::kOk);
      EXPECT_LE(f.convergence.steps, fast.fast_iterations);
      EXPECT_LT(localResidual(robot, fast, obstacles, s.w_T_obj, f.q_d0), 1e-8);
      EXPECT_LT(f.convergence.last_qdot, 1e-8);
      EXPECT_LE(localPotential(robot, fast, obstacles, s.w_T_obj, f.q_d0),
                localPotential(robot, fast, obstacles, s.w_T_obj, s.q_ready) + 1e-12);
      if (e.convergence.last_qdot < 1e-8) {
        EXPECT_LT((f.q_d0 - e.q_d0).cwiseAbs().maxCoeff(), 1e-4);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 10);  // 11 of the 12 long Euler runs have converged (measured)
}

TEST(FastSolver, GroupOptimMeetsTheKktConditionsBelowTheStartPotentialAndMatchesTheLongEulerRun) {
  PaperScenario<> s;
  const Params<double> fast = smoothParams(Solver::kFast);
  const Params<double> euler50 = smoothParams(Solver::kEuler, 50.0);
  PlannerWorkspace<double> ws;
  int compared = 0;
  int ties = 0;
  for (const Case& c : kCases) {
    const ObstacleSet<double> obstacles = obstacleFor(s, c);
    // The agreement of the long Euler run, so that both solvers plan under it.
    PoseSet<double, kMaxRobots> proposals;
    for (int r = 0; r < 2; ++r) {
      LocalResult<double> e;
      ASSERT_EQ(
          localOptim(s.robots[std::size_t(r)], euler50, ws, s.q_ready, s.w_T_obj, obstacles, e),
          Status::kOk);
      ASSERT_EQ(proposals.push(e.w_T_obj_d0), Status::kOk);
    }
    Transform<double> agreed;
    ASSERT_EQ(agreeOnObjectPose(proposals, agreed), Status::kOk);
    for (int r = 0; r < 2; ++r) {
      SCOPED_TRACE(std::string(c.name) + " robot " + std::to_string(r + 1));
      const RobotSetup<double>& robot = s.robots[std::size_t(r)];
      GroupResult<double> f;
      GroupResult<double> e;
      ASSERT_EQ(groupOptim(robot, fast, ws, s.q_ready, agreed, obstacles, f), Status::kOk);
      ASSERT_EQ(groupOptim(robot, euler50, ws, s.q_ready, agreed, obstacles, e), Status::kOk);
      const double kkt = groupResidual(robot, fast, obstacles, agreed, f.q_d);
      std::printf("%-26s robot %d: KKT residual %.3g, |q_fast - q_euler50| %.3g rad\n", c.name,
                  r + 1, kkt, (f.q_d - e.q_d).cwiseAbs().maxCoeff());
      EXPECT_LE(f.convergence.steps, fast.fast_iterations);
      EXPECT_LT(kkt, 1e-8);
      EXPECT_LT(f.convergence.last_qdot, 1e-8);
      EXPECT_FALSE(f.damped);
      // The merit: P on the constraint, from the start's projection onto it on.
      const JointVector<double> start = projectedStart(robot, fast, obstacles, agreed, s.q_ready);
      EXPECT_LE(groupPotential(robot, fast, obstacles, f.q_d),
                groupPotential(robot, fast, obstacles, start) + 1e-12);
      if (e.convergence.last_qdot < 1e-8) {
        // A tie: the start projects onto a maximum of P along the constraint
        // that is a mirror plane of the set-up, with mirror minima of equal
        // P on either side. Its slope there is rounding noise, and so is the
        // side the Euler flow falls to; the solver's side is fixed
        // (fast_group_solver.hpp). Then the minima must tie to P's rounding.
        const double p_fast = groupPotential(robot, fast, obstacles, f.q_d);
        const double p_euler = groupPotential(robot, fast, obstacles, e.q_d);
        const bool tie = (f.q_d - e.q_d).cwiseAbs().maxCoeff() >= 1e-4;
        if (tie) {
          EXPECT_LT(std::abs(p_fast - p_euler), 1e-13 * (1.0 + p_euler));
          EXPECT_LT(groupResidual(robot, fast, obstacles, agreed, e.q_d), 1e-8);
        }
        ties += tie ? 1 : 0;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 12);  // all 12 long Euler runs have converged (measured)
  EXPECT_LE(ties, 1);       // measured: elbow r1 +(0.10,0,0.15), robot 1
}

/// Where sigma_min(J_obj) < damping_sigma the Euler loop stops off the
/// agreed pose, at qdot = 0 with the damped multiplier (x~ = mu^2 lambda /
/// K_trp). Near-stretched starts (joint 4 at -0.25 and -0.4 rad, the elbow
/// almost straight) with the agreement moved by up to 10 cm along x: the fast
/// solver must find that damped fixed point, where the long Euler run has
/// converged to it.
TEST(FastSolver, GroupOptimReachesTheDampedFixedPointNearASingularity) {
  PaperScenario<> s;
  const RobotSetup<double>& robot = s.robots[0];
  const Params<double> fast = smoothParams(Solver::kFast);
  const Params<double> euler50 = smoothParams(Solver::kEuler, 50.0);
  Params<double> early = fast;
  early.early_exit_qdot = 1e-7;
  PlannerWorkspace<double> ws;
  const ObstacleSet<double> none;
  int compared = 0;
  for (const double q2 : {0.0, 0.5}) {
    for (const double q4 : {-0.25, -0.4}) {
      for (const double dx : {0.0, 0.02, 0.05, 0.1}) {
        JointVector<double> q;
        q << 0.0, q2, 0.0, q4, 0.0, 1.0, 0.785;
        KinematicsData<double> kin;
        forwardKinematics(kin, q);
        Transform<double> agreed = robot.w_T_b * objectPose(kin, robot.ee_T_obj);
        agreed.p.x() += dx;
        SCOPED_TRACE("q2 " + std::to_string(q2) + " q4 " + std::to_string(q4) + " dx " +
                     std::to_string(dx));
        GroupResult<double> f;
        GroupResult<double> e;
        ASSERT_EQ(groupOptim(robot, fast, ws, q, agreed, none, f), Status::kOk);
        ASSERT_EQ(groupOptim(robot, euler50, ws, q, agreed, none, e), Status::kOk);
        EXPECT_TRUE(f.damped);
        ASSERT_LT(e.convergence.last_qdot, 1e-8);  // the long run has converged (measured)
        // The damped stationarity, independent of the solver: with lambda from
        // the constraint rows (K_trp x~ = mu^2 lambda), Theta + J^T lambda = 0.
        PlannerWorkspace<double> check;
        detail::prepare(fast, robot, none, check);
        Eigen::Matrix<double, 13, 1> F;
        int switches = 0;
        const Transform<double> b_T_obj_d = robot.w_T_b.inverse() * agreed;
        const Vec6<double> no_lambda = Vec6<double>::Zero();
        const double mu2 = detail::groupResidual(robot, fast, fast, check, f.q_d, no_lambda,
                                                 b_T_obj_d, switches, F);
        ASSERT_GT(mu2, 0.0);
        const Vec6<double> lambda = check.xdot / mu2;
        const double force = (check.b + check.J_obj.transpose() * lambda).norm();
        std::printf(
            "q2 %.1f q4 %.2f dx %.2f: mu^2 %.3g, |Theta + J^T lambda| %.3g, |x~| %.3g, "
            "|q_fast - q_euler50| %.3g rad\n",
            q2, q4, dx, mu2, force, check.xdot.norm() / fast.K_trp(0, 0),
            (f.q_d - e.q_d).cwiseAbs().maxCoeff());
        EXPECT_LT(force, 1e-8 * (1.0 + check.b.norm()));
        EXPECT_LT(f.convergence.last_qdot, 1e-8);
        EXPECT_LT((f.q_d - e.q_d).cwiseAbs().maxCoeff(), 1e-4);
        // The early exit (its shorter approach ends damped here too, so it
        // takes the full one) reaches the same damped fixed point.
        GroupResult<double> x;
        ASSERT_EQ(groupOptim(robot, early, ws, q, agreed, none, x), Status::kOk);
        EXPECT_TRUE(x.damped);
        EXPECT_LT((x.q_d - f.q_d).cwiseAbs().maxCoeff(), 1e-6);
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 16);
}

/// early_exit_qdot = 1e-7, as the bench runs it against the peers: the result
/// is within the peers' accuracy (1e-6 rad) of the full run's (LocalOptim:
/// after no more non-stationary iterations), and inside the limits; for LocalOptim and, under
/// the agreement of the two fast proposals, GroupOptim. One GroupOptim start
/// (elbow +(0.10, 0, 0.15), robot 1) lies exactly on a maximum of P along the
/// constraint: a small residual alone must not stop the solver there.
TEST(FastSolver, EarlyExitLandsWithinTheIssuesAccuracy) {
  PaperScenario<> s;
  const Params<double> full = smoothParams(Solver::kFast);
  Params<double> early = full;
  early.early_exit_qdot = 1e-7;
  PlannerWorkspace<double> ws;
  for (const Case& c : kCases) {
    const ObstacleSet<double> obstacles = obstacleFor(s, c);
    PoseSet<double, kMaxRobots> proposals;
    for (int r = 0; r < 2; ++r) {
      SCOPED_TRACE(std::string(c.name) + " robot " + std::to_string(r + 1) + " LocalOptim");
      const RobotSetup<double>& robot = s.robots[std::size_t(r)];
      LocalResult<double> f;
      LocalResult<double> x;
      ASSERT_EQ(localOptim(robot, full, ws, s.q_ready, s.w_T_obj, obstacles, f), Status::kOk);
      ASSERT_EQ(localOptim(robot, early, ws, s.q_ready, s.w_T_obj, obstacles, x), Status::kOk);
      EXPECT_LT((x.q_d0 - f.q_d0).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_LE(x.convergence.steps, f.convergence.steps);
      EXPECT_EQ((validateJoints<double, PandaModel>(x.q_d0, 0.0)), Status::kOk);
      ASSERT_EQ(proposals.push(f.w_T_obj_d0), Status::kOk);
    }
    Transform<double> agreed;
    ASSERT_EQ(agreeOnObjectPose(proposals, agreed), Status::kOk);
    for (int r = 0; r < 2; ++r) {
      SCOPED_TRACE(std::string(c.name) + " robot " + std::to_string(r + 1) + " GroupOptim");
      const RobotSetup<double>& robot = s.robots[std::size_t(r)];
      GroupResult<double> f;
      GroupResult<double> x;
      ASSERT_EQ(groupOptim(robot, full, ws, s.q_ready, agreed, obstacles, f), Status::kOk);
      ASSERT_EQ(groupOptim(robot, early, ws, s.q_ready, agreed, obstacles, x), Status::kOk);
      // (Not fewer iterations: its shorter approach may end farther from
      // the answer, measured 6 against 4 in "elbow r1 +(0,0.2,0.1)".)
      EXPECT_LT((x.q_d - f.q_d).cwiseAbs().maxCoeff(), 1e-6);
      EXPECT_EQ(x.damped, f.damped);
      EXPECT_EQ((validateJoints<double, PandaModel>(x.q_d, 0.0)), Status::kOk);
      EXPECT_LT(groupResidual(robot, full, obstacles, agreed, x.q_d), 1e-6);
    }
  }
}

TEST(FastSolver, NeedsTheSmoothLawAndABoundedIterationCount) {
  PaperScenario<> s;
  PlannerWorkspace<double> ws;
  ObstacleSet<double> none;
  LocalResult<double> out;
  Params<double> p = smoothParams(Solver::kFast);
  p.obstacle_law = ObstacleLaw::kPaper;  // no continuous gradient: no potential to minimise
  EXPECT_EQ(localOptim(s.robots[0], p, ws, s.q_ready, s.w_T_obj, none, out),
            Status::kInvalidArgument);
  p = smoothParams(Solver::kFast);
  p.fast_iterations = kMaxFastIterations + 1;
  EXPECT_EQ(localOptim(s.robots[0], p, ws, s.q_ready, s.w_T_obj, none, out),
            Status::kInvalidArgument);
  p = smoothParams(Solver::kFast);
  p.solver = static_cast<Solver>(7);
  EXPECT_EQ(localOptim(s.robots[0], p, ws, s.q_ready, s.w_T_obj, none, out),
            Status::kInvalidArgument);
  p = smoothParams(Solver::kFast);
  ASSERT_EQ(localOptim(s.robots[0], p, ws, s.q_ready, s.w_T_obj, none, out), Status::kOk);
  EXPECT_LT((out.q_d0 - p.q_mpb).norm(), 1e-12);  // already stationary at the ready pose
  EXPECT_EQ(out.convergence.steps, 0);
}

}  // namespace
}  // namespace coop
