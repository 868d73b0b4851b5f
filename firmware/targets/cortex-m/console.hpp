#pragma once
// Line-buffered console output over semihosting with its own number
// formatting: newlib's printf family (even integer snprintf) pulls in malloc.

#include <cstddef>
#include <cstdint>

namespace coop::cortexm {

/// Appends text to a fixed line buffer; flush() (or a full buffer) writes it.
class Console {
 public:
  Console& text(const char* s);
  Console& integer(std::int64_t v);
  /// v with `decimals` digits after the point (|v| < 9.2e18 / 10^decimals),
  /// rounded to nearest; "nan"/"inf" for non-finite values.
  Console& fixed(double v, int decimals);
  /// v as d.ddddde[+-]XX with `digits` significant digits (for small errors).
  Console& scientific(double v, int digits);
  Console& newline();
  void flush();

 private:
  void put(char c);
  static constexpr std::size_t kCapacity = 120;
  char buffer_[kCapacity + 1] = {};
  std::size_t length_ = 0;
};

/// The image's console (a static object: no heap).
Console& console();

}  // namespace coop::cortexm
