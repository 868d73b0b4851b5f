#pragma once
// Fixed-size, little-endian encoding of the negotiation datagrams, field by
// field. Layout (byte offsets; f32 = IEEE binary32, all integers little-endian):
//
// Proposal (94 bytes)
//   0 u16 magic 0x4F43   2 u8 version   3 u8 type = 1   4 u8 robot_id   5 u8 flags
//   6 u32 robot_session  10 u32 cycle   14 u64 hub_session   22 u32 round_seen
//  26 f32[3] position [m]   38 f32[4] quaternion w,x,y,z
//  54 i16[4][3] POIs object, gripper, wrist, elbow [mm]   78 tag[16]
//
// Agreement (344 bytes)
//   0 u16 magic   2 u8 version   3 u8 type = 2   4 u8 flags   5 u8 entry_count
//   6 u8 obstacle_count   7 u8 reserved = 0   8 u64 hub_session   16 u32 round
//  20 f32[3] position   32 f32[4] quaternion w,x,y,z
//  48 entries[8] x 10: u8 robot_id, u8 flags, u32 robot_session, u32 cycle
// 128 obstacles[8] x 25: u8 kind, f32[3] point, f32[3] direction
// 328 tag[16]
//
// The tag covers every byte before it. Unused entries and obstacles are zero.
// Decoding checks, in this order: size, magic, version, type, tag, then the
// content (flag bits, counts, ids, zero padding, finiteness, unit norms), and
// writes its output only when all pass. Freshness is the caller's check
// (hub/README.md, "Freshness"), because it depends on the caller's state.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "coop/kinematics/status.hpp"
#include "coop/wire/authenticator.hpp"
#include "coop/wire/byte_io.hpp"
#include "coop/wire/drop_reason.hpp"
#include "coop/wire/messages.hpp"

namespace coop::wire {

namespace detail {

inline void writeHeader(ByteWriter& w, MessageType type) {
  w.u16(kMagic);
  w.u8(kVersion);
  w.u8(static_cast<std::uint8_t>(type));
}

inline void writePose(ByteWriter& w, const WirePose& pose) {
  for (float v : pose.p) w.f32(v);
  for (float v : pose.q) w.f32(v);
}

inline bool finite3(const std::array<float, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

inline bool nearUnit(float n2) { return std::fabs(std::sqrt(n2) - 1.0f) <= kUnitTolerance; }

inline DropReason checkPose(const WirePose& pose) {
  if (!finite3(pose.p)) return DropReason::kNonFinite;
  float n2 = 0.0f;
  for (float v : pose.q) {
    if (!std::isfinite(v)) return DropReason::kNonFinite;
    n2 += v * v;
  }
  return nearUnit(n2) ? DropReason::kNone : DropReason::kNotUnit;
}

inline WirePose readPose(ByteReader& r) {
  WirePose pose;
  for (float& v : pose.p) v = r.f32();
  for (float& v : pose.q) v = r.f32();
  return pose;
}

/// Checks what every datagram shares: size, magic, version, type, tag.
inline DropReason checkEnvelope(const std::uint8_t* data, std::size_t size, MessageType type,
                                std::size_t expected_size, const Authenticator& auth) {
  if (data == nullptr || size < 4) return DropReason::kSize;
  ByteReader r(data, size);
  if (r.u16() != kMagic) return DropReason::kMagic;
  if (r.u8() != kVersion) return DropReason::kVersion;
  if (r.u8() != static_cast<std::uint8_t>(type)) return DropReason::kType;
  if (size != expected_size) return DropReason::kSize;
  const std::size_t body = expected_size - kTagBytes;
  if (!auth.verify(data, body, data + body)) return DropReason::kTag;
  return DropReason::kNone;
}

inline std::int16_t toMillimetres(float metres) {
  return static_cast<std::int16_t>(std::lround(static_cast<double>(metres) * 1000.0));
}

}  // namespace detail

/// The message type of a datagram that has at least a valid magic and version,
/// or 0. Only a hint for dispatch: decode* checks everything.
inline std::uint8_t peekType(const std::uint8_t* data, std::size_t size) {
  if (data == nullptr || size < 4) return 0;
  ByteReader r(data, size);
  if (r.u16() != kMagic || r.u8() != kVersion) return 0;
  return r.u8();
}

/// Encodes a proposal into out[0, kProposalBytes) and tags it.
/// kInvalidArgument: capacity too small, robot id 0, cycle 0 or unknown flag bits;
/// kNonFinite: a NaN or infinity; kOutOfRange: a POI beyond kMaxPoiCoordinate or a
/// quaternion that is not unit. out is untouched on error.
inline Status encodeProposal(const Proposal& m, const Authenticator& auth, std::uint8_t* out,
                             std::size_t capacity, std::size_t& written) {
  if (out == nullptr || capacity < kProposalBytes) return Status::kInvalidArgument;
  if (m.robot_id == 0 || m.cycle == 0 || (m.flags & ~proposal_flags::kAll) != 0)
    return Status::kInvalidArgument;
  const DropReason pose = detail::checkPose(m.w_T_obj_d0);
  if (pose == DropReason::kNonFinite) return Status::kNonFinite;
  if (pose != DropReason::kNone) return Status::kOutOfRange;
  for (const auto& poi : m.w_poi) {
    if (!detail::finite3(poi)) return Status::kNonFinite;
    for (float v : poi)
      if (!(std::fabs(v) <= kMaxPoiCoordinate)) return Status::kOutOfRange;
  }
  ByteWriter w(out, capacity);
  detail::writeHeader(w, MessageType::kProposal);
  w.u8(m.robot_id);
  w.u8(m.flags);
  w.u32(m.robot_session);
  w.u32(m.cycle);
  w.u64(m.hub_session);
  w.u32(m.round_seen);
  detail::writePose(w, m.w_T_obj_d0);
  for (const auto& poi : m.w_poi)
    for (float v : poi) w.i16(detail::toMillimetres(v));
  if (w.overflow() || w.size() != kProposalBodyBytes) return Status::kInvalidArgument;
  auth.tag(out, kProposalBodyBytes, out + kProposalBodyBytes);
  written = kProposalBytes;
  return Status::kOk;
}

/// Decodes and authenticates a proposal; `out` is written only when the result is kNone.
inline DropReason decodeProposal(const std::uint8_t* data, std::size_t size,
                                 const Authenticator& auth, Proposal& out) {
  const DropReason env =
      detail::checkEnvelope(data, size, MessageType::kProposal, kProposalBytes, auth);
  if (env != DropReason::kNone) return env;
  ByteReader r(data, kProposalBodyBytes);
  (void)r.u32();  // magic, version, type: checked
  Proposal m;
  m.robot_id = r.u8();
  m.flags = r.u8();
  m.robot_session = r.u32();
  m.cycle = r.u32();
  m.hub_session = r.u64();
  m.round_seen = r.u32();
  m.w_T_obj_d0 = detail::readPose(r);
  bool poi_in_range = true;
  for (auto& poi : m.w_poi) {
    for (float& v : poi) {
      const std::int16_t mm = r.i16();
      // -32768 mm is beyond kMaxPoiCoordinate: the encoder never writes it.
      poi_in_range = poi_in_range && mm != INT16_MIN;
      v = static_cast<float>(mm) / 1000.0f;
    }
  }
  if (r.overflow()) return DropReason::kSize;
  if (m.robot_id == 0 || m.cycle == 0 || (m.flags & ~proposal_flags::kAll) != 0 || !poi_in_range)
    return DropReason::kMalformed;
  const DropReason pose = detail::checkPose(m.w_T_obj_d0);
  if (pose != DropReason::kNone) return pose;
  out = m;
  return DropReason::kNone;
}

/// Encodes an agreement into out[0, kAgreementBytes) and tags it.
/// kInvalidArgument: capacity, counts, ids (0 or repeated), flag bits, kind, session 0;
/// kNonFinite / kOutOfRange as for proposals (and line directions). out untouched on error.
inline Status encodeAgreement(const Agreement& m, const Authenticator& auth, std::uint8_t* out,
                              std::size_t capacity, std::size_t& written) {
  if (out == nullptr || capacity < kAgreementBytes) return Status::kInvalidArgument;
  if (m.hub_session == 0 || (m.flags & ~agreement_flags::kAll) != 0 || m.entry_count > kMaxRobots ||
      m.obstacle_count > kMaxObstacles)
    return Status::kInvalidArgument;
  const DropReason pose = detail::checkPose(m.w_T_obj_d);
  if (pose == DropReason::kNonFinite) return Status::kNonFinite;
  if (pose != DropReason::kNone) return Status::kOutOfRange;
  for (std::size_t i = 0; i < m.entry_count; ++i) {
    const AgreementEntry& e = m.entries[i];
    if (e.robot_id == 0 || (e.flags & ~entry_flags::kAll) != 0) return Status::kInvalidArgument;
    for (std::size_t j = 0; j < i; ++j)
      if (m.entries[j].robot_id == e.robot_id) return Status::kInvalidArgument;
  }
  for (std::size_t i = 0; i < m.obstacle_count; ++i) {
    const WireObstacle& o = m.obstacles[i];
    if (o.kind != ObstacleKind::kPoint && o.kind != ObstacleKind::kLine)
      return Status::kInvalidArgument;
    if (!detail::finite3(o.p) || !detail::finite3(o.dir)) return Status::kNonFinite;
    if (o.kind == ObstacleKind::kLine &&
        !detail::nearUnit(o.dir[0] * o.dir[0] + o.dir[1] * o.dir[1] + o.dir[2] * o.dir[2]))
      return Status::kOutOfRange;
  }
  ByteWriter w(out, capacity);
  detail::writeHeader(w, MessageType::kAgreement);
  w.u8(m.flags);
  w.u8(m.entry_count);
  w.u8(m.obstacle_count);
  w.u8(0);
  w.u64(m.hub_session);
  w.u32(m.round);
  detail::writePose(w, m.w_T_obj_d);
  for (std::size_t i = 0; i < kMaxRobots; ++i) {
    if (i >= m.entry_count) {
      w.zeros(kAgreementEntryBytes);
      continue;
    }
    const AgreementEntry& e = m.entries[i];
    w.u8(e.robot_id);
    w.u8(e.flags);
    w.u32(e.robot_session);
    w.u32(e.cycle);
  }
  for (std::size_t i = 0; i < kMaxObstacles; ++i) {
    if (i >= m.obstacle_count) {
      w.zeros(kObstacleBytes);
      continue;
    }
    const WireObstacle& o = m.obstacles[i];
    w.u8(static_cast<std::uint8_t>(o.kind));
    for (float v : o.p) w.f32(v);
    // A point has no direction: always (0, 0, 1) on the wire.
    if (o.kind == ObstacleKind::kPoint) {
      w.f32(0.0f);
      w.f32(0.0f);
      w.f32(1.0f);
    } else {
      for (float v : o.dir) w.f32(v);
    }
  }
  if (w.overflow() || w.size() != kAgreementBodyBytes) return Status::kInvalidArgument;
  auth.tag(out, kAgreementBodyBytes, out + kAgreementBodyBytes);
  written = kAgreementBytes;
  return Status::kOk;
}

/// Decodes and authenticates an agreement; `out` is written only when the result is kNone.
inline DropReason decodeAgreement(const std::uint8_t* data, std::size_t size,
                                  const Authenticator& auth, Agreement& out) {
  const DropReason env =
      detail::checkEnvelope(data, size, MessageType::kAgreement, kAgreementBytes, auth);
  if (env != DropReason::kNone) return env;
  ByteReader r(data, kAgreementBodyBytes);
  (void)r.u32();
  Agreement m;
  m.flags = r.u8();
  m.entry_count = r.u8();
  m.obstacle_count = r.u8();
  const bool reserved_zero = r.u8() == 0;
  m.hub_session = r.u64();
  m.round = r.u32();
  m.w_T_obj_d = detail::readPose(r);
  if (!reserved_zero || m.hub_session == 0 || (m.flags & ~agreement_flags::kAll) != 0 ||
      m.entry_count > kMaxRobots || m.obstacle_count > kMaxObstacles)
    return DropReason::kMalformed;
  bool malformed = false;
  for (std::size_t i = 0; i < kMaxRobots; ++i) {
    if (i >= m.entry_count) {
      malformed = !r.zeros(kAgreementEntryBytes) || malformed;
      continue;
    }
    AgreementEntry& e = m.entries[i];
    e.robot_id = r.u8();
    e.flags = r.u8();
    e.robot_session = r.u32();
    e.cycle = r.u32();
    if (e.robot_id == 0 || (e.flags & ~entry_flags::kAll) != 0) malformed = true;
    for (std::size_t j = 0; j < i; ++j)
      if (m.entries[j].robot_id == e.robot_id) malformed = true;
  }
  bool non_finite = false;
  bool not_unit = false;
  for (std::size_t i = 0; i < kMaxObstacles; ++i) {
    if (i >= m.obstacle_count) {
      malformed = !r.zeros(kObstacleBytes) || malformed;
      continue;
    }
    WireObstacle& o = m.obstacles[i];
    const std::uint8_t kind = r.u8();
    for (float& v : o.p) v = r.f32();
    for (float& v : o.dir) v = r.f32();
    if (kind > static_cast<std::uint8_t>(ObstacleKind::kLine)) {
      malformed = true;
      continue;
    }
    o.kind = static_cast<ObstacleKind>(kind);
    if (!detail::finite3(o.p) || !detail::finite3(o.dir)) {
      non_finite = true;
    } else if (o.kind == ObstacleKind::kPoint) {
      // Exactly the encoder's (+0, +0, 1): no other bit pattern (not even -0) is accepted.
      if (o.dir[0] != 0.0f || o.dir[1] != 0.0f || o.dir[2] != 1.0f || std::signbit(o.dir[0]) ||
          std::signbit(o.dir[1]))
        malformed = true;
    } else if (!detail::nearUnit(o.dir[0] * o.dir[0] + o.dir[1] * o.dir[1] + o.dir[2] * o.dir[2])) {
      not_unit = true;
    }
  }
  if (r.overflow()) return DropReason::kSize;
  if (malformed) return DropReason::kMalformed;
  const DropReason pose = detail::checkPose(m.w_T_obj_d);
  if (pose != DropReason::kNone) return pose;
  if (non_finite) return DropReason::kNonFinite;
  if (not_unit) return DropReason::kNotUnit;
  out = m;
  return DropReason::kNone;
}

}  // namespace coop::wire
