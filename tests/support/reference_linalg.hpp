#pragma once
// Independent dense linear algebra for the tests' checks (Eigen's SVD and
// QR), compiled once in coop_test_support: instantiating those decompositions
// costs tens of seconds of compile time in every file that uses them.

#include "coop/kinematics/jacobian.hpp"

namespace coop::test {

/// The smallest singular value of a 6 x 7 Jacobian (Eigen::JacobiSVD).
double smallestSingularValue(const Jacobian<double>& J);

/// The least-squares solution lambda of J^T lambda = f (column-pivoting QR).
Vec6<double> leastSquaresMultiplier(const Jacobian<double>& J, const JointVector<double>& f);

}  // namespace coop::test
