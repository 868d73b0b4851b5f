// SodiumAuthenticator: its tag is crypto_auth's (HMAC-SHA-512-256) truncated to
// wire::kTagBytes, for every message length, however often the keyed state is
// reused; verify accepts exactly that tag.
#include "coop/linux/sodium_authenticator.hpp"

#include <gtest/gtest.h>
#include <sodium.h>

#include <array>
#include <cstdint>
#include <vector>

#include "wire_test_support.hpp"

namespace coop {
namespace {

TEST(SodiumAuthenticator, TagIsCryptoAuthTruncatedForEveryLength) {
  const linux_target::Key key = test::keyOf(7);
  const linux_target::SodiumAuthenticator auth(key);
  std::vector<std::uint8_t> msg(400);
  randombytes_buf(msg.data(), msg.size());
  for (std::size_t len = 0; len <= msg.size(); ++len) {
    SCOPED_TRACE(len);
    unsigned char expected[crypto_auth_BYTES];
    crypto_auth(expected, msg.data(), len, key.data());
    std::array<std::uint8_t, wire::kTagBytes> tag{};
    auth.tag(msg.data(), len, tag.data());
    for (std::size_t i = 0; i < wire::kTagBytes; ++i) ASSERT_EQ(tag[i], expected[i]);
    EXPECT_TRUE(auth.verify(msg.data(), len, tag.data()));
    tag[len % wire::kTagBytes] ^= 0x01;
    EXPECT_FALSE(auth.verify(msg.data(), len, tag.data()));
  }
}

TEST(SodiumAuthenticator, AnotherKeyGivesAnotherTag) {
  const linux_target::SodiumAuthenticator a(test::keyOf(1));
  const linux_target::SodiumAuthenticator b(test::keyOf(2));
  const std::array<std::uint8_t, 78> msg{};
  std::array<std::uint8_t, wire::kTagBytes> tag{};
  a.tag(msg.data(), msg.size(), tag.data());
  EXPECT_TRUE(a.verify(msg.data(), msg.size(), tag.data()));
  EXPECT_FALSE(b.verify(msg.data(), msg.size(), tag.data()));
}

}  // namespace
}  // namespace coop
