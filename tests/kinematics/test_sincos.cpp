#include <gtest/gtest.h>

#include <cmath>

#include "coop/kinematics/sincos.hpp"

namespace coop {
namespace {

TEST(SinCos, MatchesTheCLibraryOverTwoTurns) {
  double worst = 0.0;
  for (int i = -200000; i <= 200000; ++i) {
    const double x = i * (4.0 * 3.14159265358979323846 / 200000.0) * 1.0000001;
    double s;
    double c;
    sinCos(x, s, c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 4.5e-16);
}

TEST(SinCos, FloatIsAccurateToSinglePrecision) {
  float worst = 0.0f;
  for (int i = -20000; i <= 20000; ++i) {
    const float x = static_cast<float>(i) * 0.00031415926f * 1.3f;
    float s;
    float c;
    sinCos(x, s, c);
    worst = std::max({worst, std::abs(s - static_cast<float>(std::sin(double(x)))),
                      std::abs(c - static_cast<float>(std::cos(double(x))))});
  }
  EXPECT_LT(worst, 5e-7f);
}

TEST(SinCos, IsExactAtZeroAndKeepsSignsAtQuadrantEdges) {
  double s;
  double c;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sinCos(3.14159265358979323846 / 2, s, c);
  EXPECT_NEAR(s, 1.0, 1e-16);
  EXPECT_NEAR(c, 0.0, 1e-16);
  sinCos(-3.14159265358979323846, s, c);
  EXPECT_NEAR(s, 0.0, 1e-15);
  EXPECT_NEAR(c, -1.0, 1e-16);
}

}  // namespace
}  // namespace coop

namespace coop {
namespace {

TEST(SinCos, ArrayVersionGivesTheScalarVersionsBits) {
  Eigen::Array<double, 7, 1> x;
  Eigen::Array<double, 7, 1> s;
  Eigen::Array<double, 7, 1> c;
  for (int i = -3000; i <= 3000; ++i) {
    for (int k = 0; k < 7; ++k) x(k) = i * 0.0023 + k * 0.91 - 3.0;
    sinCosArray(x, s, c);
    for (int k = 0; k < 7; ++k) {
      double ss;
      double cc;
      sinCos(x(k), ss, cc);
      ASSERT_EQ(s(k) + 0.0, ss + 0.0) << x(k);  // + 0.0 folds -0 into +0
      ASSERT_EQ(c(k) + 0.0, cc + 0.0) << x(k);
    }
  }
}

}  // namespace
}  // namespace coop
