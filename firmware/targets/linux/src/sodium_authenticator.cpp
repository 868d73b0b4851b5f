#include "coop/linux/sodium_authenticator.hpp"

#include <sodium.h>

#include <cstdlib>

namespace coop::linux_target {

static_assert(crypto_auth_KEYBYTES == kKeyBytes, "crypto_auth key size");
static_assert(crypto_auth_BYTES >= wire::kTagBytes, "tag truncation");

static_assert(crypto_auth_BYTES == crypto_auth_hmacsha512256_BYTES,
              "crypto_auth is HMAC-SHA-512-256");

namespace {

/// The full HMAC of msg from the keyed state (copied: the state is plain data).
void fullTag(const crypto_auth_hmacsha512256_state& keyed, const std::uint8_t* msg, std::size_t len,
             unsigned char* full) {
  crypto_auth_hmacsha512256_state st = keyed;
  crypto_auth_hmacsha512256_update(&st, msg, len);
  crypto_auth_hmacsha512256_final(&st, full);
  sodium_memzero(&st, sizeof st);
}

}  // namespace

SodiumAuthenticator::SodiumAuthenticator(const Key& key) {
  // sodium_init is idempotent and thread-safe; it fails only without an entropy source.
  if (sodium_init() < 0) std::abort();
  crypto_auth_hmacsha512256_init(&keyed_, key.data(), key.size());
}

SodiumAuthenticator::~SodiumAuthenticator() { sodium_memzero(&keyed_, sizeof keyed_); }

void SodiumAuthenticator::tag(const std::uint8_t* msg, std::size_t len, std::uint8_t* tag) const {
  unsigned char full[crypto_auth_BYTES];
  fullTag(keyed_, msg, len, full);
  for (std::size_t i = 0; i < wire::kTagBytes; ++i) tag[i] = full[i];
}

bool SodiumAuthenticator::verify(const std::uint8_t* msg, std::size_t len,
                                 const std::uint8_t* tag) const {
  unsigned char full[crypto_auth_BYTES];
  fullTag(keyed_, msg, len, full);
  return sodium_memcmp(full, tag, wire::kTagBytes) == 0;
}

std::uint64_t randomSessionId() {
  if (sodium_init() < 0) std::abort();
  std::uint64_t id = 0;
  while (id == 0) randombytes_buf(&id, sizeof id);
  return id;
}

}  // namespace coop::linux_target
