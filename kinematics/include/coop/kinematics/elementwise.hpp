#pragma once
// One elementwise formula, written once, evaluated in the form each target
// runs best. A kernel is a generic callable whose operands are either whole
// fixed-size arrays (the host: Eigen's vector arithmetic, and branch-free
// clamps, which keep the host's cycle constant) or single coefficients (the
// flash-constrained images, COOP_PLANNER_COMPACT, which have no vector unit:
// there each evaluated array term was its own loop over a stack array, so
// one pass per coefficient costs a fraction of it). The kernel's operations
// are the same either way, in the same order: the same bits in double; in
// float Eigen's vectorised square root (EIGEN_FAST_MATH) is within an ulp or
// two of the correctly rounded one (tests/kinematics/test_elementwise.cpp).
// The clamps and the root below take either kind of operand, so one kernel
// serves both.

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>

namespace coop::elementwise {

/// x clamped to [0, 1].
template <typename Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
Scalar clampUnit(Scalar x) {
  return std::min(std::max(x, Scalar(0)), Scalar(1));
}
template <typename Derived>
auto clampUnit(const Eigen::ArrayBase<Derived>& x) {
  using Scalar = typename Derived::Scalar;
  return x.max(Scalar(0)).min(Scalar(1));
}

/// The smaller of x and the scalar s.
template <typename Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
Scalar minWith(Scalar x, Scalar s) {
  return std::min(x, s);
}
template <typename Derived>
auto minWith(const Eigen::ArrayBase<Derived>& x, typename Derived::Scalar s) {
  return x.min(s);
}

/// The larger of x and the scalar s.
template <typename Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
Scalar maxWith(Scalar x, Scalar s) {
  return std::max(x, s);
}
template <typename Derived>
auto maxWith(const Eigen::ArrayBase<Derived>& x, typename Derived::Scalar s) {
  return x.max(s);
}

/// The square root of x.
template <typename Scalar, std::enable_if_t<std::is_arithmetic_v<Scalar>, int> = 0>
Scalar squareRoot(Scalar x) {
  return std::sqrt(x);
}
template <typename Derived>
auto squareRoot(const Eigen::ArrayBase<Derived>& x) {
  return x.sqrt();
}

namespace detail {
template <typename X, bool = std::is_arithmetic_v<X>>
struct Types {
  using Plain = X;
  using Scalar = X;
};
template <typename X>
struct Types<X, false> {
  using Plain = typename X::PlainObject;
  using Scalar = typename X::Scalar;
};
}  // namespace detail

/// The type a kernel computes in for an operand of type X: X for a scalar,
/// the plain array of an array expression; and its scalar.
template <typename X>
using Plain = typename detail::Types<std::decay_t<X>>::Plain;
template <typename X>
using ScalarOf = typename detail::Types<std::decay_t<X>>::Scalar;

namespace detail {
/// An operand for the whole-array form: a scalar, or an array whose
/// coefficients are in memory (a plain array, or a matrix's .array()), as it
/// is (no copy); any other array expression evaluated once.
template <typename X>
decltype(auto) wholeOperand(const X& x) {
  if constexpr (std::is_arithmetic_v<X>) {
    return (x);
  } else if constexpr ((X::Flags & Eigen::DirectAccessBit) != 0) {
    return (x);
  } else {
    return typename X::PlainObject(x);
  }
}

/// Coefficient i of an array operand; a scalar operand as it is.
template <typename X>
auto coefficientOf(const X& x, Eigen::Index i) {
  if constexpr (std::is_arithmetic_v<X>) {
    return x;
  } else {
    return x.coeff(i);
  }
}
}  // namespace detail

/// The Array of kernel(operands...) elementwise: on whole arrays on the host,
/// a coefficient at a time in the compact images. Operands: array
/// expressions of Array's size, or scalars (the same for every element). A
/// kernel returns a plain value (Plain of its operand), never an Eigen
/// expression: one would refer to the kernel's locals after it returned.
/// Forced inline, so that the kernel's arithmetic meets its operands'
/// (measured 2026-12-25: an out-of-line obstacle distance cost the host's
/// fixed LocalOptim 3 %).
template <typename Array, typename Kernel, typename... Operands>
[[gnu::always_inline]] inline Array apply(const Kernel& kernel, const Operands&... operands) {
#if !defined(COOP_PLANNER_COMPACT)
  return Array(kernel(detail::wholeOperand(operands)...));
#else
  Array out;
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    out.coeffRef(i) = kernel(detail::coefficientOf(operands, i)...);
  }
  return out;
#endif
}

/// kernel(operand, outputs...) elementwise, for a kernel that writes several
/// results (each output an array of the operand's size, taken by reference):
/// on the whole array on the host, a coefficient at a time in the compact
/// images. The kernel assigns plain values to its outputs, as apply's
/// returns them.
template <typename Kernel, typename Operand, typename... Outputs>
[[gnu::always_inline]] inline void applyInto(const Kernel& kernel, const Operand& operand,
                                             Outputs&... outputs) {
#if !defined(COOP_PLANNER_COMPACT)
  kernel(detail::wholeOperand(operand), outputs...);
#else
  for (Eigen::Index i = 0; i < operand.size(); ++i) {
    kernel(operand.coeff(i), outputs.coeffRef(i)...);
  }
#endif
}

}  // namespace coop::elementwise
