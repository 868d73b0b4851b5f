// atan2FixedCost against the C library: a dense sweep of angles at many
// magnitudes, random ratios over 80 decades, the reduction's breakpoints and
// the signed zeros. Errors in ulps of the reference's result.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "coop/kinematics/atan2.hpp"

namespace coop {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Largest error in ulps of the reference over every (y, x) handed to add().
template <typename Scalar>
struct UlpMeter {
  double worst_vs_libm = 0.0;
  double worst_vs_long_double = 0.0;

  static double ulpsOff(long double value, long double reference) {
    const Scalar r = static_cast<Scalar>(std::fabs(reference));
    const Scalar ulp = std::nextafter(r, std::numeric_limits<Scalar>::infinity()) - r;
    return static_cast<double>(std::fabs(value - reference) / ulp);
  }

  void add(Scalar y, Scalar x) {
    const Scalar ours = atan2FixedCost(y, x);
    worst_vs_libm = std::max(worst_vs_libm, ulpsOff(ours, std::atan2(y, x)));
    const long double wide = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
    worst_vs_long_double = std::max(worst_vs_long_double, ulpsOff(ours, wide));
  }

  /// Angles around the circle at magnitudes from 1e-300 (1e-30 in float) to
  /// 1e300 (1e30), random ratios over +-40 decades, and t = |y/x| swept across
  /// the reduction's breakpoints 7/16 and 11/16 in every octant.
  void sweep() {
    const double span = std::is_same<Scalar, float>::value ? 30.0 : 300.0;
    const int kAngles = 40000;
    for (double e = -span; e <= span; e += span / 5) {
      for (int i = 0; i <= kAngles; ++i) {
        const double a = -kPi + 2 * kPi * (i + 0.37) / kAngles;
        add(static_cast<Scalar>(std::sin(a) * std::pow(10.0, e)),
            static_cast<Scalar>(std::cos(a) * std::pow(10.0, e)));
      }
    }
    std::mt19937_64 gen(18);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::uniform_real_distribution<double> decade(-20.0, 20.0);
    for (int i = 0; i < 200000; ++i) {
      add(static_cast<Scalar>(unit(gen)), static_cast<Scalar>(unit(gen)));
      add(static_cast<Scalar>(unit(gen) * std::pow(10.0, decade(gen))),
          static_cast<Scalar>(unit(gen) * std::pow(10.0, decade(gen))));
    }
    for (int i = 0; i <= 20000; ++i) {
      const Scalar t = static_cast<Scalar>(0.40 + 0.32 * i / 20000.0);
      for (const Scalar sy : {Scalar(1), Scalar(-1)}) {
        for (const Scalar sx : {Scalar(1), Scalar(-1)}) {
          add(sy * t, sx);
          add(sy, sx * t);
        }
      }
    }
  }
};

TEST(Atan2FixedCost, DoubleIsWithinOneUlpOfTheCLibrary) {
  UlpMeter<double> meter;
  meter.sweep();
  std::printf("double: max %.3f ulp from std::atan2, %.3f ulp from long double\n",
              meter.worst_vs_libm, meter.worst_vs_long_double);
  EXPECT_LE(meter.worst_vs_libm, 1.0);
  // Measured 1.44 (x86-64, 80-bit long double): t = min/max rounds once
  // before the polynomial, as in fdlibm's atan2.
  if (std::numeric_limits<long double>::digits > 53) {
    EXPECT_LT(meter.worst_vs_long_double, 1.5);
  }
}

TEST(Atan2FixedCost, FloatIsWithinOneUlpOfTheCLibrary) {
  UlpMeter<float> meter;
  meter.sweep();
  std::printf("float: max %.3f ulp from std::atan2, %.3f ulp from long double\n",
              meter.worst_vs_libm, meter.worst_vs_long_double);
  EXPECT_LE(meter.worst_vs_libm, 1.0);
  EXPECT_LT(meter.worst_vs_long_double, 1.5);
}

TEST(Atan2FixedCost, SignedZerosAxesAndExtremesAsTheCLibrary) {
  const double denormal = std::numeric_limits<double>::denorm_min();
  const double huge = std::numeric_limits<double>::max();
  const double values[] = {0.0, -0.0, 1.0, -1.0, denormal, -denormal, 1e-310, huge, -huge, 3.0};
  for (const double y : values) {
    for (const double x : values) {
      const double ours = atan2FixedCost(y, x);
      const double libm = std::atan2(y, x);
      EXPECT_EQ(std::signbit(ours), std::signbit(libm)) << y << ", " << x;
      EXPECT_NEAR(ours, libm, 4.5e-16 * std::fabs(libm)) << y << ", " << x;
    }
  }
  EXPECT_EQ(atan2FixedCost(0.0, 1.0), 0.0);
  EXPECT_EQ(atan2FixedCost(1.0, 0.0), std::atan2(1.0, 0.0));
  EXPECT_EQ(atan2FixedCost(0.0, -1.0), std::atan2(0.0, -1.0));
  EXPECT_EQ(atan2FixedCost(-0.0, -1.0), std::atan2(-0.0, -1.0));
  EXPECT_EQ(atan2FixedCost(1.0f, 0.0f), std::atan2(1.0f, 0.0f));
  EXPECT_EQ(atan2FixedCost(0.0f, -1.0f), std::atan2(0.0f, -1.0f));
}

}  // namespace
}  // namespace coop
