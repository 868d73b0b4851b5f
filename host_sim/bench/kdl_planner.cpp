#include "kdl_planner.hpp"

#include <kdl/frames.hpp>

#include "support/kdl_chain.hpp"

namespace coop::bench {

namespace {

double smoothstep(double x) {
  x = std::min(std::max(x, 0.0), 1.0);
  return x * x * (3.0 - 2.0 * x);
}

KDL::Frame toKdl(const Transform<double>& t) {
  const auto& R = t.R;
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(t.p.x(), t.p.y(), t.p.z()));
}

Eigen::Vector3d toEigen(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

}  // namespace

KdlPlanner::KdlPlanner(const RobotSetup<double>& robot, const Params<double>& params)
    : robot_(robot),
      params_(params),
      chain_(test::modelChain<PandaModel>(robot.ee_T_obj)),
      fk_(chain_),
      jac_(chain_),
      q_lo_(PandaModel::kDof),
      q_hi_(PandaModel::kDof) {
  for (int i = 0; i < PandaModel::kDof; ++i) {
    q_lo_(i) = PandaModel::kQMin[static_cast<std::size_t>(i)];
    q_hi_(i) = PandaModel::kQMax[static_cast<std::size_t>(i)];
  }
}

void KdlPlanner::setTargets(const Transform<double>& w_T_goal,
                            const ObstacleSet<double, kMaxObstacles>& w_obstacles) {
  const Transform<double> b_T_w = robot_.w_T_b.inverse();
  b_T_goal_ = toKdl(b_T_w * w_T_goal);
  b_obstacles_.clear();
  for (std::size_t k = 0; k < w_obstacles.size; ++k) {
    b_obstacles_.push_back(w_obstacles.items[k].transformed(b_T_w));
  }
}

void KdlPlanner::clampToLimits(Eigen::VectorXd& q) const { q = q.cwiseMax(q_lo_).cwiseMin(q_hi_); }

// Eq. (10) A and b (with_transport), or Gamma and Theta of Eq. (13) (without:
// the object's obstacle term is left out too), plus J_obj and xdot.
void KdlPlanner::evaluate(const Eigen::VectorXd& q, bool with_transport, Terms& t) {
  const int n = PandaModel::kDof;
  const Params<double>& p = params_;
  KDL::JntArray qk(static_cast<unsigned>(n));
  qk.data = q;
  KDL::Frame b_T_obj;
  fk_.JntToCart(qk, b_T_obj);
  KDL::Jacobian Jk(static_cast<unsigned>(n));
  jac_.JntToJac(qk, Jk);
  t.J = Jk.data;
  // x~ = [p_d - p; log(R_d R^T)]: KDL::diff(a, b) = [b.p - a.p; a.M log(a.M^T b.M)].
  // KDL's GetRot returns 0 below 1e-6 rad (its epsilon), which stops the
  // iteration short of coop's by ~1e-7 rad: there the skew part of R_d R^T,
  // exact to O(angle^3), is used instead.
  const KDL::Twist err = KDL::diff(b_T_obj, b_T_goal_);
  KDL::Vector rot = err.rot;
  const KDL::Rotation E = b_T_goal_.M * b_T_obj.M.Inverse();
  const KDL::Vector skew(0.5 * (E(2, 1) - E(1, 2)), 0.5 * (E(0, 2) - E(2, 0)),
                         0.5 * (E(1, 0) - E(0, 1)));
  if (skew.Norm() < 1e-4) rot = skew;
  Eigen::VectorXd e(6);
  e << err.vel.x(), err.vel.y(), err.vel.z(), rot.x(), rot.y(), rot.z();
  t.xdot = p.K_trp * e;

  t.A = p.W3;
  t.b = p.W3 * p.K_mpb * (p.q_mpb - q);
  if (with_transport) {
    t.A += t.J.transpose() * p.W1 * t.J;
    t.b += t.J.transpose() * p.W1 * t.xdot;
  }
  // Obstacle terms: every (POI, obstacle) pair with W2 = s W_obs, v = K_obs d.
  const int segments[] = {-1, test::kKdlTcpSegment<>, test::kKdlWristSegment<>,
                          test::kKdlElbowSegment<>};
  for (int j = with_transport ? 0 : 1; j < 4; ++j) {
    Eigen::MatrixXd Jv;
    Eigen::Vector3d x;
    if (segments[j] < 0) {
      Jv = t.J.topRows(3);
      x = toEigen(b_T_obj.p);
    } else {
      KDL::Frame f;
      fk_.JntToCart(qk, f, segments[j]);
      KDL::Jacobian Jp(static_cast<unsigned>(n));
      jac_.JntToJac(qk, Jp, segments[j]);
      Jv = Jp.data.topRows(3);
      x = toEigen(f.p);
    }
    for (const Obstacle<double>& o : b_obstacles_) {
      const Eigen::Vector3d d = x - o.closestPoint(x);
      double s = 0.0;
      if (p.obstacle_law == ObstacleLaw::kSmooth) {
        s = smoothstep((p.r_obs - d.norm()) / p.obstacle_band);
      } else {
        s = d.squaredNorm() < p.r_obs * p.r_obs ? 1.0 : 0.0;
      }
      if (s == 0.0) continue;
      const Eigen::Matrix3d W2 = s * p.W_obs;
      t.A += Jv.transpose() * W2 * Jv;
      t.b += Jv.transpose() * W2 * (p.K_obs * d);
    }
  }
  // coop's joint-limit term (planner_terms.hpp, evaluateLimits): weight
  // W_lim h(depth / margin) towards the margin's edge with gain K_lim.
  const double m = p.limit_margin;
  for (int i = 0; i < n; ++i) {
    const double lo_edge = q_lo_(i) + m;
    const double hi_edge = q_hi_(i) - m;
    const double w_lo = p.W_lim * smoothstep((lo_edge - q(i)) / m);
    const double w_hi = p.W_lim * smoothstep((q(i) - hi_edge) / m);
    t.A(i, i) += w_lo + w_hi;
    t.b(i) += p.K_lim * (w_lo * (lo_edge - q(i)) + w_hi * (hi_edge - q(i)));
  }
}

Eigen::VectorXd KdlPlanner::localOptim(const Eigen::VectorXd& q_now,
                                       const Transform<double>& w_T_goal,
                                       const ObstacleSet<double, kMaxObstacles>& w_obstacles) {
  setTargets(w_T_goal, w_obstacles);
  Eigen::VectorXd q = q_now;
  clampToLimits(q);
  Terms t;
  const int steps = params_.steps();
  for (int k = 0; k < steps; ++k) {
    evaluate(q, true, t);
    const Eigen::VectorXd qdot = t.A.llt().solve(t.b);  // Eq. (9): qdot = A^-1 b
    q += qdot * params_.dt_itr;
    clampToLimits(q);
  }
  return q;
}

Eigen::VectorXd KdlPlanner::groupOptim(const Eigen::VectorXd& q_now,
                                       const Transform<double>& w_T_obj_d,
                                       const ObstacleSet<double, kMaxObstacles>& w_obstacles) {
  setTargets(w_T_obj_d, w_obstacles);
  Eigen::VectorXd q = q_now;
  clampToLimits(q);
  Terms t;
  const int steps = params_.steps();
  const double s0 = params_.damping_sigma;
  for (int k = 0; k < steps; ++k) {
    evaluate(q, false, t);
    const Eigen::LLT<Eigen::MatrixXd> gamma(t.A);
    const Eigen::MatrixXd Gi_Jt = gamma.solve(t.J.transpose());  // Gamma^-1 J^T
    const Eigen::VectorXd Gi_theta = gamma.solve(t.b);           // Gamma^-1 Theta
    Eigen::MatrixXd M = t.J * Gi_Jt;                             // J Gamma^-1 J^T
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(t.J);
    const double sigma = svd.singularValues().minCoeff();
    if (sigma < s0) {
      const double r = sigma / s0;
      M.diagonal().array() += (1.0 - r * r) * s0 * s0;
    }
    // Eq. (14): lambda = M^-1 (xdot - J Gamma^-1 Theta); Eq. (12).
    const Eigen::VectorXd lambda = M.llt().solve(t.xdot - t.J * Gi_theta);
    const Eigen::VectorXd qdot = gamma.solve(t.b + t.J.transpose() * lambda);
    q += qdot * params_.dt_itr;
    clampToLimits(q);
  }
  return q;
}

}  // namespace coop::bench
