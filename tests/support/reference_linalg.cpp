#include "support/reference_linalg.hpp"

#include <Eigen/QR>
#include <Eigen/SVD>

namespace coop::test {

// GCC 12 for 32-bit ARM (armhf) warns that JacobiSVD's singular values "may
// be used uninitialized" at -O3: a false positive inside Eigen 3.4 (compute()
// writes every one of them), which -Werror would turn into a build failure.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
double smallestSingularValue(const Jacobian<double>& J) {
  return Eigen::JacobiSVD<Jacobian<double>>(J).singularValues()(5);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

Vec6<double> leastSquaresMultiplier(const Jacobian<double>& J, const JointVector<double>& f) {
  return J.transpose().colPivHouseholderQr().solve(f);
}

}  // namespace coop::test
