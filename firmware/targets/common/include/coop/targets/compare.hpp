#pragma once
// Largest absolute difference between values computed on a target and the
// host's reference values (both as double).

#include <cmath>
#include <cstddef>

namespace coop::targets {

/// max_i |a[i] - b[i]|; infinity if any value is not finite.
inline double maxAbsDifference(const double* a, const double* b, std::size_t n) {
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::fabs(a[i] - b[i]);
    if (!std::isfinite(d)) return HUGE_VAL;
    if (d > worst) worst = d;
  }
  return worst;
}

}  // namespace coop::targets
