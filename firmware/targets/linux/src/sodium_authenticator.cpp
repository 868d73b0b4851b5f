#include "coop/linux/sodium_authenticator.hpp"

#include <sodium.h>

#include <cstdlib>

namespace coop::linux_target {

static_assert(crypto_auth_KEYBYTES == kKeyBytes, "crypto_auth key size");
static_assert(crypto_auth_BYTES >= wire::kTagBytes, "tag truncation");

SodiumAuthenticator::SodiumAuthenticator(const Key& key) : key_(key) {
  // sodium_init is idempotent and thread-safe; it fails only without an entropy source.
  if (sodium_init() < 0) std::abort();
}

SodiumAuthenticator::~SodiumAuthenticator() { sodium_memzero(key_.data(), key_.size()); }

void SodiumAuthenticator::tag(const std::uint8_t* msg, std::size_t len, std::uint8_t* tag) const {
  unsigned char full[crypto_auth_BYTES];
  crypto_auth(full, msg, len, key_.data());
  for (std::size_t i = 0; i < wire::kTagBytes; ++i) tag[i] = full[i];
}

bool SodiumAuthenticator::verify(const std::uint8_t* msg, std::size_t len,
                                 const std::uint8_t* tag) const {
  unsigned char full[crypto_auth_BYTES];
  crypto_auth(full, msg, len, key_.data());
  return sodium_memcmp(full, tag, wire::kTagBytes) == 0;
}

std::uint64_t randomSessionId() {
  if (sodium_init() < 0) std::abort();
  std::uint64_t id = 0;
  while (id == 0) randombytes_buf(&id, sizeof id);
  return id;
}

}  // namespace coop::linux_target
