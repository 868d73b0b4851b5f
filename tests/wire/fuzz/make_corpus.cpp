// Writes the seed corpus of the decoder fuzzer: valid proposals and agreements
// tagged with the fuzzer's key, and a few near misses. Run once; the output is
// committed (tests/wire/fuzz/corpus). Build by hand, e.g.
//   g++ -std=c++17 -Ifirmware/include -Ikinematics/include -Ifirmware/targets/linux/include
//     -I/usr/include/eigen3 -Itests/wire tests/wire/fuzz/make_corpus.cpp
//     firmware/targets/linux/src/sodium_authenticator.cpp -lsodium -o make_corpus
#include <cstdio>
#include <string>

#include "../wire_test_support.hpp"

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "corpus";
  coop::linux_target::Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(i);
  const coop::linux_target::SodiumAuthenticator auth(k);
  auto save = [&](const std::string& name, const std::uint8_t* b, std::size_t n) {
    std::FILE* f = std::fopen((dir + "/" + name).c_str(), "wb");
    if (f == nullptr) return;
    std::fwrite(b, 1, n, f);
    std::fclose(f);
  };
  std::uint8_t buf[coop::wire::kMaxDatagramBytes];
  std::size_t n = 0;
  coop::wire::Proposal p = coop::test::sampleProposal();
  if (coop::wire::encodeProposal(p, auth, buf, sizeof buf, n) == coop::Status::kOk) {
    save("proposal_valid", buf, n);
    save("proposal_truncated", buf, n - 5);
  }
  p.hub_session = 0;
  p.round_seen = 0;
  p.flags = 0;
  if (coop::wire::encodeProposal(p, auth, buf, sizeof buf, n) == coop::Status::kOk)
    save("proposal_join", buf, n);
  coop::wire::Agreement a = coop::test::sampleAgreement();
  if (coop::wire::encodeAgreement(a, auth, buf, sizeof buf, n) == coop::Status::kOk)
    save("agreement_valid", buf, n);
  a.entry_count = 8;
  for (std::size_t i = 0; i < 8; ++i)
    a.entries[i] = {static_cast<std::uint8_t>(i + 1), 3, static_cast<std::uint32_t>(i), 9};
  a.obstacle_count = 8;
  for (std::size_t i = 0; i < 8; ++i) {
    a.obstacles[i].kind = i % 2 ? coop::ObstacleKind::kLine : coop::ObstacleKind::kPoint;
    a.obstacles[i].p = {0.1f * static_cast<float>(i), 0.0f, 0.2f};
    a.obstacles[i].dir = {0.0f, 0.0f, 1.0f};
  }
  if (coop::wire::encodeAgreement(a, auth, buf, sizeof buf, n) == coop::Status::kOk)
    save("agreement_full", buf, n);
  a.entry_count = 0;
  a.obstacle_count = 0;
  a.flags = coop::wire::agreement_flags::kHolding | coop::wire::agreement_flags::kFault;
  if (coop::wire::encodeAgreement(a, auth, buf, sizeof buf, n) == coop::Status::kOk)
    save("agreement_empty", buf, n);
  return 0;
}
