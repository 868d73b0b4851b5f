#include "internal_load.hpp"

#include <Eigen/Dense>

namespace coop::sim {

InternalLoad internalLoad(const Wrench& hand1, const Wrench& hand2, const Mat3<double>& w_R_obj) {
  InternalLoad load;
  const Vec3<double> line = hand2.at - hand1.at;
  const double length = line.norm();
  if (length > 1e-9) load.tension = (hand2.force - hand1.force).dot(line / length) / 2.0;
  load.moment = w_R_obj.transpose() * ((hand1.moment - hand2.moment) / 2.0);
  return load;
}

InternalLoad internalLoad(const std::vector<Wrench>& hands, const Mat3<double>& w_R_obj) {
  const auto n = static_cast<Eigen::Index>(hands.size());
  if (n < 2) return InternalLoad{};
  if (n == 2) return internalLoad(hands[0], hands[1], w_R_obj);
  Vec3<double> resultant = Vec3<double>::Zero();
  Vec3<double> mean_moment = Vec3<double>::Zero();
  for (const Wrench& h : hands) {
    resultant += h.force;
    mean_moment += h.moment / static_cast<double>(n);
  }
  // The links' forces on the grasps, one column per pair; the residual.
  const Eigen::Index pairs = n * (n - 1) / 2;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * n, pairs);
  Eigen::VectorXd b(3 * n);
  Eigen::Index col = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    b.segment<3>(3 * i) =
        hands[static_cast<std::size_t>(i)].force - resultant / static_cast<double>(n);
    for (Eigen::Index j = i + 1; j < n; ++j, ++col) {
      const Vec3<double> line =
          hands[static_cast<std::size_t>(j)].at - hands[static_cast<std::size_t>(i)].at;
      if (line.norm() < 1e-9) continue;
      A.block<3, 1>(3 * i, col) = -line.normalized();
      A.block<3, 1>(3 * j, col) = line.normalized();
    }
  }
  const Eigen::VectorXd t = A.colPivHouseholderQr().solve(b);
  InternalLoad load;
  for (Eigen::Index k = 0; k < pairs; ++k)
    if (std::abs(t(k)) > std::abs(load.tension)) load.tension = t(k);
  for (const Wrench& h : hands) {
    const Vec3<double> m = w_R_obj.transpose() * (h.moment - mean_moment);
    if (m.norm() > load.moment.norm()) load.moment = m;
  }
  return load;
}

}  // namespace coop::sim
