#pragma once
// A kernel for test_elementwise: every helper of elementwise.hpp once, with
// operands that cross the clamps. Each of the test's two translation units
// (the whole-array form and the compact, per-coefficient one) instantiates
// apply with its own kernel type (ProbeKernel<Tag>), so that the two forms
// of apply never meet in one instantiation.

#include <Eigen/Core>

#include "coop/kinematics/elementwise.hpp"

namespace coop::elementwise_test {

template <typename Tag>
struct ProbeKernel {
  template <typename T, typename Scalar>
  T operator()(const T& x, const T& y, Scalar s) const {
    const T c = elementwise::clampUnit(x);
    const T lo = elementwise::minWith(x, s);
    const T hi = elementwise::maxWith(y, s);
    return T(c * y + lo - hi + elementwise::squareRoot(x * x + y * y));
  }
};

/// The probe on each coefficient with the C library's functions: what both
/// forms must give, bit for bit.
template <typename Scalar>
Scalar probeReference(Scalar x, Scalar y, Scalar s) {
  const Scalar c = x < Scalar(0) ? Scalar(0) : (x > Scalar(1) ? Scalar(1) : x);
  const Scalar lo = x < s ? x : s;
  const Scalar hi = y > s ? y : s;
  return c * y + lo - hi + std::sqrt(x * x + y * y);
}

/// A kernel with two outputs, for elementwise::applyInto.
template <typename Tag>
struct ProbePairKernel {
  template <typename T, typename Out>
  void operator()(const T& x, Out& a_out, Out& b_out) const {
    using Scalar = elementwise::ScalarOf<T>;
    const elementwise::Plain<T> c = elementwise::clampUnit(x);
    a_out = x * x + c;
    b_out = elementwise::maxWith(x, Scalar(0.5)) - c * x;
  }
};

/// ProbePairKernel on one coefficient with plain comparisons.
template <typename Scalar>
void probePairReference(Scalar x, Scalar& a, Scalar& b) {
  const Scalar c = x < Scalar(0) ? Scalar(0) : (x > Scalar(1) ? Scalar(1) : x);
  a = x * x + c;
  b = (x > Scalar(0.5) ? x : Scalar(0.5)) - c * x;
}

using Array8d = Eigen::Array<double, 8, 1>;
using Array8f = Eigen::Array<float, 8, 1>;

/// Operands across the clamps: below 0, inside [0, 1], above 1, at the edges.
inline Array8d probeX() {
  Array8d x;
  x << -1.5, -0.0, 0.0, 0.25, 0.5, 1.0, 1.0000001, 3.75;
  return x;
}
inline Array8d probeY() {
  Array8d y;
  y << 2.0, -0.3, 0.7, 0.125, -4.0, 0.5, 0.4999999, 1e-9;
  return y;
}

struct WholeArrays {};
struct PerCoefficient {};

/// apply's result in the compact form (test_elementwise_compact.cpp, built
/// with COOP_PLANNER_COMPACT).
Array8d applyCompact(const Array8d& x, const Array8d& y, double s);
Array8f applyCompact(const Array8f& x, const Array8f& y, float s);
/// applyInto's outputs in the compact form.
void applyIntoCompact(const Array8d& x, Array8d& a, Array8d& b);

}  // namespace coop::elementwise_test
