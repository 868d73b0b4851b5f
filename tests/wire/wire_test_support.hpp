#pragma once
// Valid sample messages and keys shared by the wire tests.

#include "coop/linux/sodium_authenticator.hpp"
#include "coop/wire/codec.hpp"

namespace coop::test {

inline linux_target::Key keyOf(std::uint8_t seed) {
  linux_target::Key k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return k;
}

inline wire::Proposal sampleProposal() {
  wire::Proposal p;
  p.robot_id = 2;
  p.flags = wire::proposal_flags::kLocalOk | wire::proposal_flags::kLimitActive;
  p.robot_session = 0xA1B2C3D4u;
  p.cycle = 123456u;
  p.hub_session = 0x0123456789ABCDEFull;
  p.round_seen = 98765u;
  p.w_T_obj_d0.p = {0.5f, -0.25f, 0.75f};
  const float s = 0.5f;
  p.w_T_obj_d0.q = {s, s, -s, s};
  p.w_poi = {{{0.5f, -0.25f, 0.75f}, {0.4f, -0.2f, 0.7f}, {0.3f, -0.1f, 0.9f}, {0.1f, 0.0f, 0.6f}}};
  return p;
}

inline wire::Agreement sampleAgreement() {
  wire::Agreement a;
  a.hub_session = 0xFEDCBA9876543210ull;
  a.round = 4242u;
  a.flags = wire::agreement_flags::kOk | wire::agreement_flags::kHasPose;
  a.w_T_obj_d.p = {0.1f, 0.2f, 0.3f};
  a.w_T_obj_d.q = {1.0f, 0.0f, 0.0f, 0.0f};
  a.entry_count = 3;
  a.entries[0] = {2, wire::entry_flags::kContributed | wire::entry_flags::kLive, 11u, 100u};
  a.entries[1] = {3, wire::entry_flags::kLive, 22u, 200u};
  a.entries[2] = {7, 0, 33u, 300u};
  a.obstacle_count = 2;
  a.obstacles[0].kind = ObstacleKind::kPoint;
  a.obstacles[0].p = {0.4f, 0.0f, 0.5f};
  a.obstacles[1].kind = ObstacleKind::kLine;
  a.obstacles[1].p = {0.6f, 0.1f, 0.0f};
  a.obstacles[1].dir = {0.0f, 1.0f, 0.0f};
  return a;
}

}  // namespace coop::test
