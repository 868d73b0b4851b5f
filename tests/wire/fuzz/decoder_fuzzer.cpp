// libFuzzer target for the datagram decoders. Two authenticators are used: the
// real libsodium one (everything must be rejected at or before the tag) and a
// permissive one that accepts every tag, so that the content checks behind
// the tag are fuzzed too. Invariants checked on every input:
//  - decoding never crashes or reads out of bounds (ASan/UBSan);
//  - an accepted message is finite with a unit quaternion, and re-encodes to
//    the same bytes (the decoder accepts only what the encoder can produce).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "coop/linux/sodium_authenticator.hpp"
#include "coop/wire/codec.hpp"

namespace {

class AcceptAll final : public coop::wire::Authenticator {
 public:
  void tag(const std::uint8_t*, std::size_t, std::uint8_t* t) const override {
    for (std::size_t i = 0; i < coop::wire::kTagBytes; ++i) t[i] = 0;
  }
  bool verify(const std::uint8_t*, std::size_t, const std::uint8_t*) const override { return true; }
};

void check(bool ok) {
  if (!ok) std::abort();
}

bool unitQ(const coop::wire::WirePose& p) {
  float n = 0;
  for (float v : p.q) n += v * v;
  return std::isfinite(n) && std::fabs(std::sqrt(n) - 1.0f) <= coop::wire::kUnitTolerance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coop::wire;
  static const coop::linux_target::SodiumAuthenticator sodium([] {
    coop::linux_target::Key k{};
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(i);
    return k;
  }());
  static const AcceptAll accept_all;
  for (const Authenticator* auth : {static_cast<const Authenticator*>(&sodium),
                                    static_cast<const Authenticator*>(&accept_all)}) {
    Proposal p;
    if (decodeProposal(data, size, *auth, p) == DropReason::kNone) {
      check(size == kProposalBytes && unitQ(p.w_T_obj_d0));
      std::uint8_t buf[kProposalBytes];
      std::size_t n = 0;
      check(encodeProposal(p, accept_all, buf, sizeof buf, n) == coop::Status::kOk);
      for (std::size_t i = 0; i < kProposalBodyBytes; ++i) check(buf[i] == data[i]);
    }
    Agreement a;
    if (decodeAgreement(data, size, *auth, a) == DropReason::kNone) {
      check(size == kAgreementBytes && unitQ(a.w_T_obj_d));
      check(a.entry_count <= coop::kMaxRobots && a.obstacle_count <= coop::kMaxObstacles);
      std::uint8_t buf[kAgreementBytes];
      std::size_t n = 0;
      check(encodeAgreement(a, accept_all, buf, sizeof buf, n) == coop::Status::kOk);
      for (std::size_t i = 0; i < kAgreementBodyBytes; ++i) check(buf[i] == data[i]);
    }
  }
  return 0;
}
