#pragma once
// Strict parsing of the laser tools' option values (coop-scip-sim,
// coop-laser-watch): the whole text must be the value, numbers must be finite
// and in range, lists must have exactly the expected count. A bad value
// throws OptionError naming the option, so a typo never becomes a silent
// default, a truncated number or a NaN mount pose.

#include <cstddef>
#include <string>
#include <vector>

#include "coop/laser/error.hpp"
#include "coop/laser/scan.hpp"

namespace coop::laser {

/// A bad command-line value; the tools exit with status 2 on it.
class OptionError : public LaserError {
 public:
  explicit OptionError(const std::string& what) : LaserError(what) {}
};

/// A finite number in [lo, hi].
double parseNumber(const char* text, const char* option, double lo, double hi);

/// A whole decimal integer in [lo, hi].
long parseInteger(const char* text, const char* option, long lo, long hi);

/// Exactly `count` finite numbers separated by commas ("0.478,0,1.2").
std::vector<double> parseNumberList(const char* text, const char* option, std::size_t count);

/// Three comma-separated finite numbers.
Vec3d parseVector(const char* text, const char* option);

}  // namespace coop::laser
