#pragma once
// A row of a modified (Craig) DH table, the form every model struct uses.

namespace coop {

/// One modified-DH row: T_i = RotX(alpha) TransX(a) RotZ(theta_i) TransZ(d).
/// cos/sin of alpha are stored so that the hot path does no extra trigonometry.
struct DhRow {
  double a;          ///< [m]
  double d;          ///< [m]
  double alpha;      ///< [rad]
  double cos_alpha;  ///< cos(alpha), exact for multiples of pi/2
  double sin_alpha;  ///< sin(alpha)
};

/// A DH row whose alpha is quarter_turns * pi/2 (cos/sin then exact).
constexpr DhRow dhQuarterTurns(double a, double d, int quarter_turns) {
  constexpr double kHalfPi = 1.57079632679489661923;
  const int k = ((quarter_turns % 4) + 4) % 4;
  const double c = k == 0 ? 1.0 : (k == 2 ? -1.0 : 0.0);
  const double s = k == 1 ? 1.0 : (k == 3 ? -1.0 : 0.0);
  return DhRow{a, d, quarter_turns * kHalfPi, c, s};
}

}  // namespace coop
