#include "console.hpp"

#include <cmath>

#include "semihosting.hpp"

namespace coop::cortexm {

Console& console() {
  static Console instance;
  return instance;
}

void Console::put(char c) {
  if (length_ == kCapacity) flush();
  buffer_[length_++] = c;
}

void Console::flush() {
  if (length_ == 0) return;
  buffer_[length_] = '\0';
  semihostWrite(buffer_);
  length_ = 0;
}

Console& Console::text(const char* s) {
  while (*s != '\0') put(*s++);
  return *this;
}

Console& Console::integer(std::int64_t v) {
  // Magnitude as unsigned so that INT64_MIN is printed correctly.
  std::uint64_t m = v < 0 ? 0u - static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v);
  if (v < 0) put('-');
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + static_cast<int>(m % 10u));
    m /= 10u;
  } while (m != 0u);
  while (n > 0) put(digits[--n]);
  return *this;
}

Console& Console::fixed(double v, int decimals) {
  if (std::isnan(v)) return text("nan");
  if (std::isinf(v)) return text(v < 0 ? "-inf" : "inf");
  if (v < 0) {
    put('-');
    v = -v;
  }
  double scale = 1.0;
  for (int i = 0; i < decimals; ++i) scale *= 10.0;
  const auto scaled = static_cast<std::uint64_t>(v * scale + 0.5);
  const auto whole = static_cast<std::uint64_t>(scaled / static_cast<std::uint64_t>(scale));
  std::uint64_t frac = scaled - whole * static_cast<std::uint64_t>(scale);
  integer(static_cast<std::int64_t>(whole));
  if (decimals > 0) {
    put('.');
    char digits[20];
    for (int i = decimals - 1; i >= 0; --i) {
      digits[i] = static_cast<char>('0' + static_cast<int>(frac % 10u));
      frac /= 10u;
    }
    for (int i = 0; i < decimals; ++i) put(digits[i]);
  }
  return *this;
}

Console& Console::scientific(double v, int digits) {
  if (std::isnan(v)) return text("nan");
  if (std::isinf(v)) return text(v < 0 ? "-inf" : "inf");
  if (v == 0.0) return text("0");
  if (v < 0) {
    put('-');
    v = -v;
  }
  int exponent = 0;
  while (v >= 10.0) {
    v /= 10.0;
    ++exponent;
  }
  while (v < 1.0) {
    v *= 10.0;
    --exponent;
  }
  // Rounding to `digits` may carry into a new leading digit (9.99 -> 10.0).
  double half_ulp = 0.5;
  for (int i = 1; i < digits; ++i) half_ulp /= 10.0;
  if (v + half_ulp >= 10.0) {
    v /= 10.0;
    ++exponent;
  }
  fixed(v, digits - 1);
  put('e');
  put(exponent < 0 ? '-' : '+');
  const int e = exponent < 0 ? -exponent : exponent;
  if (e < 10) put('0');
  return integer(e);
}

Console& Console::newline() {
  put('\n');
  flush();
  return *this;
}

}  // namespace coop::cortexm
