#pragma once
// The message authenticator the codec calls. The heap-free core knows only
// this interface; the Linux hub and node plug in libsodium
// (coop/linux/sodium_authenticator.hpp), a bare-metal port its own MAC.

#include <cstddef>
#include <cstdint>

namespace coop::wire {

/// Length of the (truncated) authentication tag on every datagram [bytes].
inline constexpr std::size_t kTagBytes = 16;

/// Computes and checks a kTagBytes tag over a byte string with a pre-shared key.
class Authenticator {
 public:
  /// Writes the tag of msg[0, len) into tag[0, kTagBytes).
  virtual void tag(const std::uint8_t* msg, std::size_t len, std::uint8_t* tag) const = 0;
  /// True when tag[0, kTagBytes) is the tag of msg[0, len). Must compare in constant time.
  virtual bool verify(const std::uint8_t* msg, std::size_t len, const std::uint8_t* tag) const = 0;

 protected:
  Authenticator() = default;
  Authenticator(const Authenticator&) = default;
  Authenticator& operator=(const Authenticator&) = default;
  ~Authenticator() = default;  // never deleted through this interface
};

}  // namespace coop::wire
