#pragma once
// The libsodium authenticator of the Linux hub and node: crypto_auth
// (HMAC-SHA-512-256) with a 32-byte pre-shared key, tag truncated to
// wire::kTagBytes, compared in constant time (sodium_memcmp). The keyed HMAC
// state (the hashes of the padded key blocks) is computed once and copied per
// message, which halves the SHA-512 compressions of a short datagram's tag;
// the tag is crypto_auth's, byte for byte.

#include <sodium.h>

#include <array>
#include <cstddef>
#include <cstdint>

#include "coop/wire/authenticator.hpp"

namespace coop::linux_target {

inline constexpr std::size_t kKeyBytes = 32;  // crypto_auth_KEYBYTES
using Key = std::array<std::uint8_t, kKeyBytes>;

class SodiumAuthenticator final : public wire::Authenticator {
 public:
  /// Initialises libsodium (sodium_init) and keys the HMAC state.
  explicit SodiumAuthenticator(const Key& key);
  ~SodiumAuthenticator();
  SodiumAuthenticator(const SodiumAuthenticator&) = delete;
  SodiumAuthenticator& operator=(const SodiumAuthenticator&) = delete;

  void tag(const std::uint8_t* msg, std::size_t len, std::uint8_t* tag) const override;
  bool verify(const std::uint8_t* msg, std::size_t len, const std::uint8_t* tag) const override;

 private:
  crypto_auth_hmacsha512256_state keyed_{};  // after init with the key, before any message
};

/// 64 random bits from the operating system (randombytes_buf); never 0.
std::uint64_t randomSessionId();

}  // namespace coop::linux_target
