#pragma once
// The potential P(q) whose stationary points are the fixed points of
// Algorithm 1 under the smooth obstacle law, for the paper's isotropic gains
// (W1 K_trp = k_t I, W_obs K_obs = k_o I, W3 K_mpb = k_m I):
//
//   P(q) = k_t/2 (|p_d - p(q)|^2 + |log(R_d R(q)^T)|^2)
//        + k_o sum_{POI j, obstacle o} Phi(|d_jo(q)|)
//        + k_m/2 |q - q_mpb|^2
//        + K_lim W_lim m^2 sum_i (H2((q_lo,i + m - q_i)/m) + H2((q_i - q_hi,i + m)/m))
//
// with Phi(rho) = int_rho^inf r h((r_obs - r)/band) dr, so that
// -dPhi/dq = h J_v^T d (the smooth law's W2 v / k_o), and H2(x) = int_0^x y h(y) dy
// (the limit term's K_lim w (edge - q)). The angular half of the transport term
// is an exact potential: for phi = log(R_d R^T), d(|phi|^2/2) = -phi^T J_w dq
// because J_r^-1(phi)^T phi = phi; with a non-isotropic W1 K_trp it would not be.
// Then -grad P(q) = b(q) of Eq. (10), so b(q*) = 0 at Algorithm 1's fixed point.

#include "coop/planner.hpp"

namespace coop::bench {

struct PotentialProblem {
  RobotSetup<double> robot;
  Params<double> params;  ///< must use ObstacleLaw::kSmooth and isotropic gains
  Transform<double> b_T_goal;
  std::vector<Obstacle<double>> b_obstacles;
  /// GroupOptim's objective (group_problem.hpp) drops the transport term and
  /// the object POI; LocalOptim's potential has both.
  bool with_transport = true;
  int first_poi = 0;
};

PotentialProblem makePotentialProblem(const RobotSetup<double>& robot, const Params<double>& params,
                                      const Transform<double>& w_T_goal,
                                      const ObstacleSet<double, kMaxObstacles>& w_obstacles);

/// P(q); writes -b(q) (the analytic gradient) to grad when it is non-null.
double potential(const PotentialProblem& problem, const JointVector<double>& q,
                 JointVector<double>* grad);

/// Central differences of f: JointVector -> R^rows at q (step h), one column per joint.
template <int kRows, typename F>
Eigen::Matrix<double, kRows, PandaModel::kDof> centralDifferences(F&& f,
                                                                  const JointVector<double>& q,
                                                                  double h) {
  Eigen::Matrix<double, kRows, PandaModel::kDof> D;
  for (int i = 0; i < PandaModel::kDof; ++i) {
    JointVector<double> a = q;
    JointVector<double> b = q;
    a(i) += h;
    b(i) -= h;
    D.col(i) = (f(a) - f(b)) / (2.0 * h);
  }
  return D;
}

/// Central finite-difference gradient of P (step h).
JointVector<double> potentialGradientFd(const PotentialProblem& problem,
                                        const JointVector<double>& q, double h = 1e-6);

}  // namespace coop::bench
