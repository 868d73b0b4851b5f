#pragma once
// Status values of the heap-free core: kinematics and firmware report errors
// through these, never through exceptions or errno.

#include <cstdint>

namespace coop {

enum class [[nodiscard]] Status : std::uint8_t{
    kOk = 0,
    kNonFinite,            ///< an input held NaN or infinity
    kOutOfRange,           ///< an input lies outside its admissible range (e.g. joint limits)
    kInvalidArgument,      ///< a count, size or option that makes no sense (e.g. dt <= 0)
    kNotPositiveDefinite,  ///< a weight matrix that must be positive definite is not
    kCapacityExceeded,     ///< more items than the compile-time capacity
    kIllConditioned,       ///< the result is not well defined (e.g. antipodal mean)
};

/// A short English name of a status, for logs and tools.
constexpr const char* toString(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kNonFinite:
      return "non_finite_input";
    case Status::kOutOfRange:
      return "out_of_range";
    case Status::kInvalidArgument:
      return "invalid_argument";
    case Status::kNotPositiveDefinite:
      return "not_positive_definite";
    case Status::kCapacityExceeded:
      return "capacity_exceeded";
    case Status::kIllConditioned:
      return "ill_conditioned";
  }
  return "unknown";
}

}  // namespace coop
