#pragma once
// Branch-free atan2 for the planner's hot path (the SO(3) log map). The C
// library's atan2 takes different paths for different arguments (glibc's
// varies by thousands of instructions with the ratio, and differs from
// newlib's), which made the planner's instruction count depend on its input.
// This one runs the same instructions for every finite (y, x), needs no libm
// and, like sincos.hpp, gives the same bits on every IEEE target built without
// fused multiply-add. Accuracy (tests/kinematics/test_atan2.cpp, against a
// long-double reference): within 1 ulp in double, and in float.
//
// Method (fdlibm's s_atan.c / s_atanf.c, their coefficients): t = min/max of
// |y|, |x| in [0, 1]; atan t = atan c + atan((t - c) / (1 + c t)) with c = 0,
// 1/2 or 1 picked by where t lies, so the reduced argument stays below 7/16
// where the minimax polynomial holds; then the octant from the swap and the
// signs, the octant's offset folded into the constant atan c. Every choice is
// an index into a small table or a product with an exact 0 or 1, never a
// branch.

#include <cmath>
#include <type_traits>

namespace coop {

namespace atan2_detail {

/// The constants per scalar. kHi + kLo (a double-double, or float-float, of
/// the exact value) is offset + sign * atan(c) for the octant o (offset 0,
/// pi/2, pi, pi/2; sign +, -, -, +) and the reduction point c = 0, 1/2, 1,
/// at index 3 o + k; folding the octant's offset into one constant rounds
/// once instead of twice. tail() is fdlibm's polynomial.
template <typename Scalar>
struct Constants;

template <>
struct Constants<double> {
  static constexpr double kC[3] = {0.0, 0.5, 1.0};
  static constexpr double kHi[12] = {0.0,
                                     0.46364760900080609,
                                     0.78539816339744828,
                                     1.5707963267948966,
                                     1.1071487177940904,
                                     0.78539816339744828,
                                     3.1415926535897931,
                                     2.677945044588987,
                                     2.3561944901923448,
                                     1.5707963267948966,
                                     2.0344439357957027,
                                     2.3561944901923448};
  static constexpr double kLo[12] = {0.0,
                                     2.2698777452961687e-17,
                                     3.061616997868383e-17,
                                     6.123233995736766e-17,
                                     9.4044713735663794e-17,
                                     3.061616997868383e-17,
                                     1.2246467991473532e-16,
                                     1.5527705369303147e-16,
                                     9.1848509936051484e-17,
                                     6.123233995736766e-17,
                                     2.841996617907152e-17,
                                     9.1848509936051484e-17};

  /// x p(x^2) with atan(x) = x - x p(x^2) for |x| < 7/16 (s_atan.c: error
  /// below 2^-75.78 relative).
  static double tail(double x) {
    const double z = x * x;
    const double w = z * z;
    const double s1 =
        z * (3.33333333333329318027e-01 +
             w * (1.42857142725034663711e-01 +
                  w * (9.09088713343650656196e-02 +
                       w * (6.66107313738753120669e-02 +
                            w * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)))));
    const double s2 =
        w * (-1.99999999998764832476e-01 +
             w * (-1.11111104054623557880e-01 +
                  w * (-7.69187620504482999495e-02 +
                       w * (-5.83357013379057348645e-02 + w * -3.65315727442169155270e-02))));
    return x * (s1 + s2);
  }
};

template <>
struct Constants<float> {
  static constexpr float kC[3] = {0.0f, 0.5f, 1.0f};
  static constexpr float kHi[12] = {0.0f,        0.463647604f, 0.785398185f, 1.57079637f,
                                    1.10714877f, 0.785398185f, 3.14159274f,  2.67794514f,
                                    2.3561945f,  1.57079637f,  2.03444386f,  2.3561945f};
  static constexpr float kLo[12] = {0.0f,
                                    5.01215869e-09f,
                                    -2.18556941e-08f,
                                    -4.37113883e-08f,
                                    -4.87235496e-08f,
                                    -2.18556941e-08f,
                                    -8.74227766e-08f,
                                    -9.24349379e-08f,
                                    -5.96244032e-09f,
                                    -4.37113883e-08f,
                                    8.05100555e-08f,
                                    -5.96244032e-09f};

  /// s_atanf.c's shorter kernel (|atan(x)/x - p(x)| < 2^-25.5 for |x| < 7/16).
  static float tail(float x) {
    const float z = x * x;
    const float w = z * z;
    const float s1 = z * (3.3333328366e-01f + w * (1.4253635705e-01f + w * 6.1687607318e-02f));
    const float s2 = w * (-1.9999158382e-01f + w * -1.0648017377e-01f);
    return x * (s1 + s2);
  }
};

}  // namespace atan2_detail

/// atan2(y, x) in [-pi, pi], the same instructions for every finite input
/// (signed zeros as std::atan2: atan2(+-0, -0) = +-pi). Not for inf or NaN.
template <typename Scalar>
Scalar atan2FixedCost(Scalar y, Scalar x) {
  static_assert(std::is_same<Scalar, double>::value || std::is_same<Scalar, float>::value,
                "atan2FixedCost needs float or double");
  using K = atan2_detail::Constants<Scalar>;
  const Scalar one(1);
  // Signs as exact factors +-1: |v| = v * sign, -0 counts as negative.
  const int y_neg = std::signbit(y) ? 1 : 0;
  const int x_neg = std::signbit(x) ? 1 : 0;
  const Scalar y_sign = one - Scalar(2 * y_neg);
  const Scalar ay = y * y_sign;
  const Scalar ax = x * (one - Scalar(2 * x_neg));
  // t = min / max in [0, 1]; a product with an exact 0 or 1 selects exactly.
  const int swap = ay > ax ? 1 : 0;
  const Scalar sw = Scalar(swap);
  const Scalar num = sw * ax + (one - sw) * ay;
  const Scalar den_raw = sw * ay + (one - sw) * ax;
  // (0, 0): t = 0 / 1. Tested as 'not > 0' (den_raw >= 0): an == test would
  // compile to a branch on the unordered flag.
  const Scalar den = den_raw + Scalar(den_raw > Scalar(0) ? 0 : 1);
  const Scalar t = num / den;
  // atan t = atan c + atan r, r = (t - c) / (1 + c t), |r| < 7/16: t - c and
  // c t are exact (Sterbenz; c a power of 2).
  const int k = (t >= Scalar(0.4375) ? 1 : 0) + (t >= Scalar(0.6875) ? 1 : 0);
  const Scalar r = (t - K::kC[k]) / (one + K::kC[k] * t);
  // Octant o = swap + 2 (x < 0): angle = offset(o) + sign(o) atan t with
  // offset + sign atan c in one constant; sign * r and sign * tail are exact.
  const int o = swap + 2 * x_neg;
  const Scalar sign = Scalar(1 - 2 * ((swap + x_neg) & 1));
  const int i = 3 * o + k;
  const Scalar angle = K::kHi[i] - ((sign * K::tail(r) - K::kLo[i]) - sign * r);
  return angle * y_sign;
}

}  // namespace coop
