#include "option_values.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace coop::laser {
namespace {

std::string shortest(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

[[noreturn]] void fail(const char* option, const char* text, const std::string& expected) {
  throw OptionError(std::string("bad value for ") + option + ": '" + text + "' (expected " +
                    expected + ")");
}

// strtod over [begin, stop), where stop is the end of the text or a comma.
bool readNumber(const char* begin, const char* stop, double& value) {
  if (begin == stop) return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtod(begin, &end);
  return end == stop && errno == 0 && std::isfinite(value);
}

}  // namespace

double parseNumber(const char* text, const char* option, double lo, double hi) {
  double value = 0.0;
  if (!readNumber(text, text + std::strlen(text), value) || value < lo || value > hi) {
    fail(option, text, "a number in [" + shortest(lo) + ", " + shortest(hi) + "]");
  }
  return value;
}

long parseInteger(const char* text, const char* option, long lo, long hi) {
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || errno != 0 || value < lo || value > hi) {
    fail(option, text, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return value;
}

std::vector<double> parseNumberList(const char* text, const char* option, std::size_t count) {
  const auto bad = [&] {
    fail(option, text, std::to_string(count) + " finite numbers separated by commas");
  };
  std::vector<double> values;
  const char* begin = text;
  while (true) {
    const char* stop = begin + std::strcspn(begin, ",");
    double value = 0.0;
    if (!readNumber(begin, stop, value)) bad();
    values.push_back(value);
    if (*stop == '\0') break;
    begin = stop + 1;
  }
  if (values.size() != count) bad();
  return values;
}

Vec3d parseVector(const char* text, const char* option) {
  const std::vector<double> v = parseNumberList(text, option, 3);
  return Vec3d(v[0], v[1], v[2]);
}

}  // namespace coop::laser
