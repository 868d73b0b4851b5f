#include "support/reference_linalg.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

namespace coop::test {

double smallestSingularValue(const Jacobian<double>& J) {
  return Eigen::JacobiSVD<Jacobian<double>>(J).singularValues()(5);
}

Vec6<double> leastSquaresMultiplier(const Jacobian<double>& J, const JointVector<double>& f) {
  return J.transpose().colPivHouseholderQr().solve(f);
}

}  // namespace coop::test
