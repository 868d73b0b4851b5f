#pragma once
// Explicit little-endian field writers and readers over a fixed byte buffer.
// Every wire field goes through these, one at a time, so the encoding does not
// depend on the host's byte order, struct padding or float layout (IEEE 754
// binary32 is assumed, which every supported target has).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace coop::wire {

static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4,
              "the wire format needs IEEE 754 binary32 floats");

/// Writes fields into buf[0, capacity); a write past the end sets overflow()
/// and is discarded, so callers check once at the end.
class ByteWriter {
 public:
  ByteWriter(std::uint8_t* buf, std::size_t capacity) : buf_(buf), capacity_(capacity) {}

  void u8(std::uint8_t v) {
    if (!room(1)) return;
    buf_[pos_++] = v;
  }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v & 0xFFu));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    u16(static_cast<std::uint16_t>(v & 0xFFFFu));
    u16(static_cast<std::uint16_t>(v >> 16));
  }
  void u64(std::uint64_t v) {
    u32(static_cast<std::uint32_t>(v & 0xFFFFFFFFu));
    u32(static_cast<std::uint32_t>(v >> 32));
  }
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  /// A float by its bit pattern (copying one scalar, never a struct).
  void f32(float v) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    u32(bits);
  }
  void zeros(std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) u8(0);
  }

  std::size_t size() const { return pos_; }
  bool overflow() const { return overflow_; }

 private:
  bool room(std::size_t n) {
    if (overflow_ || capacity_ - pos_ < n) {
      overflow_ = true;
      return false;
    }
    return true;
  }
  std::uint8_t* buf_;
  std::size_t capacity_;
  std::size_t pos_ = 0;
  bool overflow_ = false;
};

/// Reads fields from buf[0, size); a read past the end returns 0 and sets overflow().
class ByteReader {
 public:
  ByteReader(const std::uint8_t* buf, std::size_t size) : buf_(buf), size_(size) {}

  std::uint8_t u8() {
    if (overflow_ || pos_ >= size_) {
      overflow_ = true;
      return 0;
    }
    return buf_[pos_++];
  }
  std::uint16_t u16() {
    const std::uint16_t lo = u8();
    const std::uint16_t hi = u8();
    return static_cast<std::uint16_t>(lo | (hi << 8));
  }
  std::uint32_t u32() {
    const std::uint32_t lo = u16();
    const std::uint32_t hi = u16();
    return lo | (hi << 16);
  }
  std::uint64_t u64() {
    const std::uint64_t lo = u32();
    const std::uint64_t hi = u32();
    return lo | (hi << 32);
  }
  std::int16_t i16() { return static_cast<std::int16_t>(u16()); }
  float f32() {
    const std::uint32_t bits = u32();
    float v = 0.0f;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  /// True when the next n bytes are all zero (reserved and unused slots).
  bool zeros(std::size_t n) {
    bool all = true;
    for (std::size_t i = 0; i < n; ++i) all = (u8() == 0) && all;
    return all;
  }

  std::size_t position() const { return pos_; }
  bool overflow() const { return overflow_; }

 private:
  const std::uint8_t* buf_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool overflow_ = false;
};

}  // namespace coop::wire
