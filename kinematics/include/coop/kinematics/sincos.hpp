#pragma once
// Branch-free sine and cosine for joint angles. The C library's sin/cos take
// different paths (and instruction counts) for different arguments and differ
// between glibc and newlib; this kernel runs the same instructions for every
// |x| below a few thousand radians and gives the same bits on every IEEE target
// built without fused multiply-add. Accuracy: about 1 ulp for |x| <= 2 pi.

#include <type_traits>

#include <Eigen/Core>

#include "coop/kinematics/elementwise.hpp"

namespace coop {

namespace sincos_detail {
// Minimax kernels on [-pi/4, pi/4] (fdlibm's __kernel_sin / __kernel_cos).
constexpr double kS1 = -1.66666666666666324348e-01;
constexpr double kS2 = 8.33333333332248946124e-03;
constexpr double kS3 = -1.98412698298579493134e-04;
constexpr double kS4 = 2.75573137070700676789e-06;
constexpr double kS5 = -2.50507602534068634195e-08;
constexpr double kS6 = 1.58969099521155010221e-10;
constexpr double kC1 = 4.16666666666666019037e-02;
constexpr double kC2 = -1.38888888888741095749e-03;
constexpr double kC3 = 2.48015872894767294178e-05;
constexpr double kC4 = -2.75573143513906633035e-07;
constexpr double kC5 = 2.08757232129817482790e-09;
constexpr double kC6 = -1.13596475577881948265e-11;
constexpr double kTwoOverPi = 6.36619772367581382433e-01;
// pi/2 split in three parts (Cody-Waite), each exact in its leading bits.
constexpr double kPio2Hi = 1.57079632673412561417e+00;
constexpr double kPio2Mid = 6.07710050630396597660e-11;
constexpr double kPio2Lo = 2.02226624879595063154e-21;

// Out of line in the flash-constrained images (COOP_PLANNER_COMPACT): one
// copy of the kernel's code for every caller (inlined, forward kinematics and
// the rotations' callers each took one: +928 B of the M7 image's flash,
// measured 2026-12-25). Inlined on the host (see sinCosArray).
#if defined(COOP_PLANNER_COMPACT)
#define COOP_SINCOS_KERNEL_LINKAGE __attribute__((noinline))
#else
#define COOP_SINCOS_KERNEL_LINKAGE __attribute__((always_inline)) inline
#endif

/// The kernel, for elementwise::applyInto: on a fixed-size array (every
/// coefficient at once, as Eigen's vector arithmetic) or on one scalar, the
/// same operations either way, so the same bits.
struct SinCosKernel {
  template <typename X, typename Out>
  COOP_SINCOS_KERNEL_LINKAGE void operator()(const X& x, Out& s_out, Out& c_out) const {
    using T = elementwise::Plain<X>;
    using Scalar = elementwise::ScalarOf<X>;
    const Scalar magic =
        std::is_same<Scalar, float>::value ? Scalar(12582912.0f) : Scalar(6755399441055744.0);
    const T k = (x * Scalar(kTwoOverPi) + magic) - magic;
    const T r = ((x - k * Scalar(kPio2Hi)) - k * Scalar(kPio2Mid)) - k * Scalar(kPio2Lo);
    const T z = r * r;
    const T ps =
        Scalar(kS2) + z * (Scalar(kS3) + z * (Scalar(kS4) + z * (Scalar(kS5) + z * Scalar(kS6))));
    const T sin_r = r + r * z * (Scalar(kS1) + z * ps);
    const T pc = Scalar(kC1) +
                 z * (Scalar(kC2) +
                      z * (Scalar(kC3) + z * (Scalar(kC4) + z * (Scalar(kC5) + z * Scalar(kC6)))));
    const T cos_r = Scalar(1) - Scalar(0.5) * z + z * z * pc;
    // Quadrant k mod 4 as 0/1 arithmetic, no branch: odd = k mod 2 swaps sin
    // and cos, m = floor(k / 2) flips both signs when odd. floor(y / 2) of an
    // integer y is round(y / 2 - 1/4), by the same magic-number rounding.
    const T m = (k * Scalar(0.5) - Scalar(0.25) + magic) - magic;
    const T odd = k - Scalar(2) * m;
    const T m_odd = m - Scalar(2) * ((m * Scalar(0.5) - Scalar(0.25) + magic) - magic);
    const T flip = Scalar(1) - Scalar(2) * m_odd;
    const T even = Scalar(1) - odd;
    // sin x = flip * (even sin_r + odd cos_r); cos x = flip * (even cos_r - odd sin_r).
    s_out = flip * (even * sin_r + odd * cos_r);
    c_out = flip * (even * cos_r - odd * sin_r);
  }
};
}  // namespace sincos_detail

/// sin and cos of every coefficient of a fixed-size array at once (vectorised
/// by Eigen on the host; a coefficient at a time in the flash-constrained
/// images, COOP_PLANNER_COMPACT, which have no vector unit: elementwise.hpp).
/// Precondition: every x finite and |x| < 1e5. Forced inline (as its kernel
/// on the host, and sinCos): GCC's own choice moved with unrelated changes to
/// forward kinematics (out of line, the call and the arrays' copies cost the
/// host's fixed LocalOptim up to 0.4 %, measured 2026-12-25).
template <typename Derived>
[[gnu::always_inline]] inline void sinCosArray(const Eigen::ArrayBase<Derived>& x,
                                               Eigen::ArrayBase<Derived>& s_out,
                                               Eigen::ArrayBase<Derived>& c_out) {
  elementwise::applyInto(sincos_detail::SinCosKernel{}, x.derived(), s_out.derived(),
                         c_out.derived());
}

/// Writes sin(x) and cos(x): the array kernel on one scalar (the same bits
/// as sinCosArray). Precondition: x finite and |x| < 1e5.
template <typename Scalar>
[[gnu::always_inline]] inline void sinCos(Scalar x, Scalar& s, Scalar& c) {
  static_assert(std::is_floating_point<Scalar>::value, "sinCos needs a floating-point type");
  sincos_detail::SinCosKernel{}(x, s, c);
}

}  // namespace coop
