#include "coop/wire/codec.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "coop/linux/sodium_authenticator.hpp"
#include "support/allocation_counter.hpp"
#include "wire_test_support.hpp"

namespace coop {
namespace {

using wire::DropReason;

class CodecTest : public ::testing::Test {
 protected:
  linux_target::SodiumAuthenticator auth{test::keyOf(1)};
  linux_target::SodiumAuthenticator other{test::keyOf(2)};

  std::vector<std::uint8_t> encode(const wire::Proposal& p, const wire::Authenticator& a) {
    std::vector<std::uint8_t> buf(wire::kMaxDatagramBytes);
    std::size_t n = 0;
    EXPECT_EQ(wire::encodeProposal(p, a, buf.data(), buf.size(), n), Status::kOk);
    buf.resize(n);
    return buf;
  }
  std::vector<std::uint8_t> encode(const wire::Agreement& m, const wire::Authenticator& a) {
    std::vector<std::uint8_t> buf(wire::kMaxDatagramBytes);
    std::size_t n = 0;
    EXPECT_EQ(wire::encodeAgreement(m, a, buf.data(), buf.size(), n), Status::kOk);
    buf.resize(n);
    return buf;
  }
  // Re-tags a modified body so that the content checks behind the tag are reached.
  void retag(std::vector<std::uint8_t>& b) {
    auth.tag(b.data(), b.size() - wire::kTagBytes, b.data() + b.size() - wire::kTagBytes);
  }
  static void putF32(std::vector<std::uint8_t>& b, std::size_t at, float v) {
    wire::ByteWriter w(b.data() + at, 4);
    w.f32(v);
  }
};

TEST_F(CodecTest, SizesAreThoseOfTheReadme) {
  EXPECT_EQ(wire::kProposalBytes, 94u);
  EXPECT_LT(wire::kProposalBytes, 100u);
  EXPECT_EQ(wire::kAgreementBytes, 344u);
  EXPECT_EQ(encode(test::sampleProposal(), auth).size(), wire::kProposalBytes);
  EXPECT_EQ(encode(test::sampleAgreement(), auth).size(), wire::kAgreementBytes);
}

TEST_F(CodecTest, ProposalRoundTripsExactly) {
  const wire::Proposal p = test::sampleProposal();
  const auto bytes = encode(p, auth);
  wire::Proposal q;
  ASSERT_EQ(wire::decodeProposal(bytes.data(), bytes.size(), auth, q), DropReason::kNone);
  EXPECT_EQ(q.robot_id, p.robot_id);
  EXPECT_EQ(q.flags, p.flags);
  EXPECT_EQ(q.robot_session, p.robot_session);
  EXPECT_EQ(q.cycle, p.cycle);
  EXPECT_EQ(q.hub_session, p.hub_session);
  EXPECT_EQ(q.round_seen, p.round_seen);
  EXPECT_EQ(q.w_T_obj_d0.p, p.w_T_obj_d0.p);
  EXPECT_EQ(q.w_T_obj_d0.q, p.w_T_obj_d0.q);
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(q.w_poi[i][k], p.w_poi[i][k], 0.0005f);
}

TEST_F(CodecTest, ProposalBytesAreLittleEndianFieldByField) {
  const auto b = encode(test::sampleProposal(), auth);
  EXPECT_EQ(b[0], 0x43);  // 'C'
  EXPECT_EQ(b[1], 0x4F);  // 'O'
  EXPECT_EQ(b[2], wire::kVersion);
  EXPECT_EQ(b[3], 1);
  EXPECT_EQ(b[4], 2);
  EXPECT_EQ(b[6], 0xD4);  // robot_session 0xA1B2C3D4, low byte first
  EXPECT_EQ(b[9], 0xA1);
  EXPECT_EQ(b[14], 0xEF);  // hub_session low byte
  EXPECT_EQ(b[21], 0x01);
  // position x = 0.5f = 0x3F000000
  EXPECT_EQ(b[26], 0x00);
  EXPECT_EQ(b[29], 0x3F);
  // object POI x = 500 mm = 0x01F4
  EXPECT_EQ(b[54], 0xF4);
  EXPECT_EQ(b[55], 0x01);
}

TEST_F(CodecTest, AgreementRoundTripsExactly) {
  const wire::Agreement a = test::sampleAgreement();
  const auto bytes = encode(a, auth);
  wire::Agreement b;
  ASSERT_EQ(wire::decodeAgreement(bytes.data(), bytes.size(), auth, b), DropReason::kNone);
  EXPECT_EQ(b.hub_session, a.hub_session);
  EXPECT_EQ(b.round, a.round);
  EXPECT_EQ(b.flags, a.flags);
  EXPECT_EQ(b.w_T_obj_d.p, a.w_T_obj_d.p);
  EXPECT_EQ(b.w_T_obj_d.q, a.w_T_obj_d.q);
  ASSERT_EQ(b.entry_count, a.entry_count);
  for (std::size_t i = 0; i < a.entry_count; ++i) {
    EXPECT_EQ(b.entries[i].robot_id, a.entries[i].robot_id);
    EXPECT_EQ(b.entries[i].flags, a.entries[i].flags);
    EXPECT_EQ(b.entries[i].robot_session, a.entries[i].robot_session);
    EXPECT_EQ(b.entries[i].cycle, a.entries[i].cycle);
  }
  ASSERT_EQ(b.obstacle_count, a.obstacle_count);
  for (std::size_t i = 0; i < a.obstacle_count; ++i) {
    EXPECT_EQ(b.obstacles[i].kind, a.obstacles[i].kind);
    EXPECT_EQ(b.obstacles[i].p, a.obstacles[i].p);
  }
  EXPECT_EQ(b.obstacles[1].dir, a.obstacles[1].dir);
  ASSERT_NE(b.entryFor(7), nullptr);
  EXPECT_EQ(b.entryFor(7)->cycle, 300u);
  EXPECT_EQ(b.entryFor(9), nullptr);
}

TEST_F(CodecTest, EverySingleByteChangeOfAProposalIsRejected) {
  const auto good = encode(test::sampleProposal(), auth);
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (int delta : {1, 0x80, 0xFF}) {
      auto bad = good;
      bad[i] = static_cast<std::uint8_t>(bad[i] + delta);
      wire::Proposal out;
      out.cycle = 7;
      EXPECT_NE(wire::decodeProposal(bad.data(), bad.size(), auth, out), DropReason::kNone)
          << "byte " << i;
      EXPECT_EQ(out.cycle, 7u) << "output written for a rejected datagram";
    }
  }
}

TEST_F(CodecTest, EverySingleByteChangeOfAnAgreementIsRejected) {
  const auto good = encode(test::sampleAgreement(), auth);
  for (std::size_t i = 0; i < good.size(); ++i) {
    for (int delta : {1, 0x80, 0xFF}) {
      auto bad = good;
      bad[i] = static_cast<std::uint8_t>(bad[i] + delta);
      wire::Agreement out;
      EXPECT_NE(wire::decodeAgreement(bad.data(), bad.size(), auth, out), DropReason::kNone)
          << "byte " << i;
      EXPECT_EQ(out.round, 0u);
    }
  }
}

TEST_F(CodecTest, RejectsTruncatedAndOversizedDatagrams) {
  auto good = encode(test::sampleProposal(), auth);
  wire::Proposal p;
  for (std::size_t n = 0; n < good.size(); ++n)
    EXPECT_EQ(wire::decodeProposal(good.data(), n, auth, p), DropReason::kSize) << n;
  good.push_back(0);
  EXPECT_EQ(wire::decodeProposal(good.data(), good.size(), auth, p), DropReason::kSize);
  auto agood = encode(test::sampleAgreement(), auth);
  wire::Agreement a;
  for (std::size_t n = 4; n < agood.size(); n += 17)
    EXPECT_EQ(wire::decodeAgreement(agood.data(), n, auth, a), DropReason::kSize) << n;
  agood.resize(wire::kMaxDatagramBytes, 0);
  EXPECT_EQ(wire::decodeAgreement(agood.data(), agood.size(), auth, a), DropReason::kSize);
  EXPECT_EQ(wire::decodeAgreement(nullptr, 0, auth, a), DropReason::kSize);
}

TEST_F(CodecTest, RejectsWrongMagicVersionAndType) {
  auto b = encode(test::sampleProposal(), auth);
  wire::Proposal p;
  auto m = b;
  m[0] ^= 1;
  EXPECT_EQ(wire::decodeProposal(m.data(), m.size(), auth, p), DropReason::kMagic);
  auto v = b;
  v[2] = wire::kVersion + 1;
  retag(v);
  EXPECT_EQ(wire::decodeProposal(v.data(), v.size(), auth, p), DropReason::kVersion);
  // An agreement offered as a proposal (and the other way) is the wrong type.
  const auto a = encode(test::sampleAgreement(), auth);
  EXPECT_EQ(wire::decodeProposal(a.data(), a.size(), auth, p), DropReason::kType);
  wire::Agreement ag;
  EXPECT_EQ(wire::decodeAgreement(b.data(), b.size(), auth, ag), DropReason::kType);
}

TEST_F(CodecTest, RejectsADatagramTaggedWithAnotherKey) {
  const auto b = encode(test::sampleProposal(), other);
  wire::Proposal p;
  EXPECT_EQ(wire::decodeProposal(b.data(), b.size(), auth, p), DropReason::kTag);
  const auto a = encode(test::sampleAgreement(), other);
  wire::Agreement ag;
  EXPECT_EQ(wire::decodeAgreement(a.data(), a.size(), auth, ag), DropReason::kTag);
  EXPECT_EQ(wire::decodeAgreement(a.data(), a.size(), other, ag), DropReason::kNone);
}

TEST_F(CodecTest, RejectsNonFiniteNumbersEvenWhenAuthentic) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  for (std::size_t at : {26u, 30u, 34u, 38u, 42u, 46u, 50u}) {
    for (float bad : {nan, inf, -inf}) {
      auto b = encode(test::sampleProposal(), auth);
      putF32(b, at, bad);
      retag(b);
      wire::Proposal p;
      EXPECT_EQ(wire::decodeProposal(b.data(), b.size(), auth, p), DropReason::kNonFinite) << at;
    }
  }
  for (std::size_t at : {20u, 32u, 128u + 1u, 153u + 13u}) {
    auto b = encode(test::sampleAgreement(), auth);
    putF32(b, at, nan);
    retag(b);
    wire::Agreement a;
    EXPECT_EQ(wire::decodeAgreement(b.data(), b.size(), auth, a), DropReason::kNonFinite) << at;
  }
  // The encoder refuses them too.
  wire::Proposal p = test::sampleProposal();
  p.w_T_obj_d0.p[1] = nan;
  std::array<std::uint8_t, wire::kProposalBytes> buf{};
  std::size_t n = 0;
  EXPECT_EQ(wire::encodeProposal(p, auth, buf.data(), buf.size(), n), Status::kNonFinite);
  p = test::sampleProposal();
  p.w_poi[2][0] = inf;
  EXPECT_EQ(wire::encodeProposal(p, auth, buf.data(), buf.size(), n), Status::kNonFinite);
}

TEST_F(CodecTest, RejectsANonUnitQuaternion) {
  auto b = encode(test::sampleProposal(), auth);
  putF32(b, 38, 0.6f);  // w 0.5 -> 0.6: |q| = 1.05
  retag(b);
  wire::Proposal p;
  EXPECT_EQ(wire::decodeProposal(b.data(), b.size(), auth, p), DropReason::kNotUnit);
  auto z = encode(test::sampleAgreement(), auth);
  putF32(z, 32, 0.0f);  // all-zero quaternion
  retag(z);
  wire::Agreement a;
  EXPECT_EQ(wire::decodeAgreement(z.data(), z.size(), auth, a), DropReason::kNotUnit);
  auto line = encode(test::sampleAgreement(), auth);
  putF32(line, 153 + 17, 2.0f);  // line direction y = 2
  retag(line);
  EXPECT_EQ(wire::decodeAgreement(line.data(), line.size(), auth, a), DropReason::kNotUnit);
  wire::Proposal bad = test::sampleProposal();
  bad.w_T_obj_d0.q = {1.0f, 1.0f, 0.0f, 0.0f};
  std::array<std::uint8_t, wire::kProposalBytes> buf{};
  std::size_t n = 0;
  EXPECT_EQ(wire::encodeProposal(bad, auth, buf.data(), buf.size(), n), Status::kOutOfRange);
}

TEST_F(CodecTest, RejectsAuthenticButInconsistentContent) {
  wire::Agreement a;
  auto unknown_flag = encode(test::sampleAgreement(), auth);
  unknown_flag[4] |= 0x80;
  retag(unknown_flag);
  EXPECT_EQ(wire::decodeAgreement(unknown_flag.data(), unknown_flag.size(), auth, a),
            DropReason::kMalformed);
  auto too_many = encode(test::sampleAgreement(), auth);
  too_many[5] = 9;
  retag(too_many);
  EXPECT_EQ(wire::decodeAgreement(too_many.data(), too_many.size(), auth, a),
            DropReason::kMalformed);
  auto dirty_padding = encode(test::sampleAgreement(), auth);
  dirty_padding[48 + 7 * 10] = 1;  // unused entry slot 7
  retag(dirty_padding);
  EXPECT_EQ(wire::decodeAgreement(dirty_padding.data(), dirty_padding.size(), auth, a),
            DropReason::kMalformed);
  auto repeated = encode(test::sampleAgreement(), auth);
  repeated[48 + 10] = 2;  // entry 1 gets robot id 2 like entry 0
  retag(repeated);
  EXPECT_EQ(wire::decodeAgreement(repeated.data(), repeated.size(), auth, a),
            DropReason::kMalformed);
  wire::Proposal p;
  auto id0 = encode(test::sampleProposal(), auth);
  id0[4] = 0;
  retag(id0);
  EXPECT_EQ(wire::decodeProposal(id0.data(), id0.size(), auth, p), DropReason::kMalformed);
}

TEST_F(CodecTest, EncoderRefusesPoisOutsideTheMillimetreRange) {
  wire::Proposal p = test::sampleProposal();
  p.w_poi[3][2] = 40.0f;
  std::array<std::uint8_t, wire::kProposalBytes> buf{};
  std::size_t n = 0;
  EXPECT_EQ(wire::encodeProposal(p, auth, buf.data(), buf.size(), n), Status::kOutOfRange);
  EXPECT_EQ(wire::encodeProposal(test::sampleProposal(), auth, buf.data(), buf.size() - 1, n),
            Status::kInvalidArgument);
}

TEST_F(CodecTest, EncodeAndDecodeDoNotAllocate) {
  const wire::Proposal p = test::sampleProposal();
  const wire::Agreement a = test::sampleAgreement();
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf{};
  std::size_t n = 0;
  test::AllocationScope scope;
  for (int i = 0; i < 10; ++i) {
    (void)wire::encodeProposal(p, auth, buf.data(), buf.size(), n);
    wire::Proposal q;
    (void)wire::decodeProposal(buf.data(), n, auth, q);
    (void)wire::encodeAgreement(a, auth, buf.data(), buf.size(), n);
    wire::Agreement b;
    (void)wire::decodeAgreement(buf.data(), n, auth, b);
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace coop
