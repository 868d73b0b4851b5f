#pragma once
// Why a datagram was dropped, and per-reason counters. The codec reports the
// first eight; the hub and the node add the freshness and membership reasons.

#include <array>
#include <cstddef>
#include <cstdint>

namespace coop::wire {

enum class DropReason : std::uint8_t {
  kNone = 0,      ///< accepted
  kSize,          ///< not exactly the size of its type (truncated or oversized)
  kMagic,         ///< not a coop datagram
  kVersion,       ///< another protocol version
  kType,          ///< unknown or unexpected message type
  kTag,           ///< authentication failed (forged, corrupted, wrong key)
  kMalformed,     ///< authenticated but inconsistent: unknown flag bits, counts, ids, padding
  kNonFinite,     ///< a NaN or infinite number
  kNotUnit,       ///< quaternion (or line direction) not of unit norm
  kStale,         ///< fresh check failed: replayed, old session, old cycle or round
  kDuplicate,     ///< the same datagram again (already applied)
  kUnknownRobot,  ///< robot id not configured (hub) or not addressed (node)
  kCount
};

inline constexpr std::size_t kDropReasonCount = static_cast<std::size_t>(DropReason::kCount);

constexpr const char* toString(DropReason r) {
  switch (r) {
    case DropReason::kNone:
      return "none";
    case DropReason::kSize:
      return "size";
    case DropReason::kMagic:
      return "magic";
    case DropReason::kVersion:
      return "version";
    case DropReason::kType:
      return "type";
    case DropReason::kTag:
      return "tag";
    case DropReason::kMalformed:
      return "malformed";
    case DropReason::kNonFinite:
      return "non_finite";
    case DropReason::kNotUnit:
      return "not_unit";
    case DropReason::kStale:
      return "stale";
    case DropReason::kDuplicate:
      return "duplicate";
    case DropReason::kUnknownRobot:
      return "unknown_robot";
    case DropReason::kCount:
      break;
  }
  return "unknown";
}

/// Dropped datagrams by reason.
struct DropCounters {
  std::array<std::uint64_t, kDropReasonCount> by_reason{};

  void count(DropReason r) {
    if (r != DropReason::kNone && r < DropReason::kCount) ++by_reason[static_cast<std::size_t>(r)];
  }
  std::uint64_t operator[](DropReason r) const { return by_reason[static_cast<std::size_t>(r)]; }
  std::uint64_t total() const {
    std::uint64_t t = 0;
    for (std::size_t i = 1; i < kDropReasonCount; ++i) t += by_reason[i];
    return t;
  }
};

}  // namespace coop::wire
