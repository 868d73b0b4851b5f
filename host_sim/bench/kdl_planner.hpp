#pragma once
// Algorithms 1 and 2 written "the usual way", as the reference peer of the
// benchmark: orocos KDL (ChainFkSolverPos_recursive, ChainJntToJacSolver) for
// the kinematics and dynamic-size Eigen (MatrixXd, LLT, JacobiSVD) for the
// solves, with Eq. (10) and Eq. (12)-(14) built literally as the paper writes
// them (A, b; Gamma, Theta, lambda), the damping rule of DESIGN.md with
// sigma_min from an SVD, and coop's joint-limit term. Double only; allocates.

#include <Eigen/Dense>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "coop/planner.hpp"

namespace coop::bench {

class KdlPlanner {
 public:
  KdlPlanner(const RobotSetup<double>& robot, const Params<double>& params);

  /// Algorithm 1 from q_now towards w_T_goal; returns q_d0.
  Eigen::VectorXd localOptim(const Eigen::VectorXd& q_now, const Transform<double>& w_T_goal,
                             const ObstacleSet<double, kMaxObstacles>& w_obstacles);
  /// Algorithm 2 under the agreed pose w_T_obj_d; returns q_d.
  Eigen::VectorXd groupOptim(const Eigen::VectorXd& q_now, const Transform<double>& w_T_obj_d,
                             const ObstacleSet<double, kMaxObstacles>& w_obstacles);

 private:
  struct Terms {
    Eigen::MatrixXd A;     // kDof x kDof: Eq. (10) A, or Gamma of Eq. (13)
    Eigen::VectorXd b;     // kDof: Eq. (10) b, or Theta of Eq. (13)
    Eigen::MatrixXd J;     // 6 x kDof: J_obj
    Eigen::VectorXd xdot;  // 6: K_trp x~
  };
  void setTargets(const Transform<double>& w_T_goal,
                  const ObstacleSet<double, kMaxObstacles>& w_obstacles);
  void evaluate(const Eigen::VectorXd& q, bool with_transport, Terms& t);
  void clampToLimits(Eigen::VectorXd& q) const;

  RobotSetup<double> robot_;
  Params<double> params_;
  KDL::Chain chain_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainJntToJacSolver jac_;
  KDL::Frame b_T_goal_;
  std::vector<Obstacle<double>> b_obstacles_;
  Eigen::VectorXd q_lo_, q_hi_;
};

}  // namespace coop::bench
