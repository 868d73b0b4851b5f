#include "potential.hpp"

#include <cmath>

namespace coop::bench {

namespace {

double smoothstep(double x) {
  x = std::min(std::max(x, 0.0), 1.0);
  return x * x * (3.0 - 2.0 * x);
}
// int_0^x h(y) dy and int_0^x y h(y) dy, extended by h = 1 beyond 1 and 0 below 0.
double integralH1(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 0.5 + (x - 1.0);
  return x * x * x - 0.5 * x * x * x * x;
}
double integralH2(double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 0.35 + 0.5 * (x * x - 1.0);
  const double x4 = x * x * x * x;
  return 0.75 * x4 - 0.4 * x4 * x;
}

}  // namespace

PotentialProblem makePotentialProblem(const RobotSetup<double>& robot, const Params<double>& params,
                                      const Transform<double>& w_T_goal,
                                      const ObstacleSet<double, kMaxObstacles>& w_obstacles) {
  PotentialProblem p;
  p.robot = robot;
  p.params = params;
  const Transform<double> b_T_w = robot.w_T_b.inverse();
  p.b_T_goal = b_T_w * w_T_goal;
  for (std::size_t k = 0; k < w_obstacles.size; ++k) {
    p.b_obstacles.push_back(w_obstacles.items[k].transformed(b_T_w));
  }
  return p;
}

double potential(const PotentialProblem& problem, const JointVector<double>& q,
                 JointVector<double>* grad) {
  const Params<double>& p = problem.params;
  const double k_t = (p.W1 * p.K_trp)(0, 0);
  const double k_o = (p.W_obs * p.K_obs)(0, 0);
  const double k_m = (p.W3 * p.K_mpb)(0, 0);
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  const Transform<double> b_T_obj = objectPose(kin, problem.robot.ee_T_obj);
  const Vec6<double> e = poseError(problem.b_T_goal, b_T_obj);
  const double k_x = problem.with_transport ? k_t : 0.0;
  double value = 0.5 * k_x * e.squaredNorm();
  const JointVector<double> dq = q - p.q_mpb;
  value += 0.5 * k_m * dq.squaredNorm();
  JointVector<double> b = JointVector<double>::Zero();
  if (grad != nullptr) {
    Jacobian<double> J;
    objectJacobian(kin, problem.robot.ee_T_obj, J);
    b = k_x * J.transpose() * e - k_m * dq;
  }
  for (int j = problem.first_poi; j < kPoiCount; ++j) {
    const Poi poi = kAllPois[static_cast<std::size_t>(j)];
    const Vec3<double> x = poiPosition(kin, problem.robot.ee_T_obj, poi);
    LinearJacobian<double> Jv;
    if (grad != nullptr) poiLinearJacobian(kin, problem.robot.ee_T_obj, poi, Jv);
    for (const Obstacle<double>& o : problem.b_obstacles) {
      const Vec3<double> d = x - o.closestPoint(x);
      const double X = (p.r_obs - d.norm()) / p.obstacle_band;
      value += k_o * p.obstacle_band * (p.r_obs * integralH1(X) - p.obstacle_band * integralH2(X));
      if (grad != nullptr) b += k_o * smoothstep(X) * (Jv.transpose() * d);
    }
  }
  const double m = p.limit_margin;
  for (int i = 0; i < PandaModel::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double y_lo = PandaModel::kQMin[k] + m - q(i);
    const double y_hi = q(i) - (PandaModel::kQMax[k] - m);
    value += p.K_lim * p.W_lim * m * m * (integralH2(y_lo / m) + integralH2(y_hi / m));
    b(i) += p.K_lim * p.W_lim * (smoothstep(y_lo / m) * y_lo - smoothstep(y_hi / m) * y_hi);
  }
  if (grad != nullptr) *grad = -b;
  return value;
}

JointVector<double> potentialGradientFd(const PotentialProblem& problem,
                                        const JointVector<double>& q, double h) {
  const auto P = [&](const JointVector<double>& x) {
    return Eigen::Matrix<double, 1, 1>(potential(problem, x, nullptr));
  };
  return centralDifferences<1>(P, q, h).transpose();
}

}  // namespace coop::bench
