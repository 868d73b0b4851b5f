#pragma once
// The two datagrams of the negotiation (DESIGN.md "The network"), as plain
// values. Their byte layout is in codec.hpp; the freshness rules that bind them
// together are in hub/README.md ("Freshness").
//
//   Proposal  robot -> hub   94 bytes (78 + 16-byte tag)
//   Agreement hub -> robots 344 bytes (328 + 16-byte tag)

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "coop/kinematics/so3.hpp"
#include "coop/kinematics/transform.hpp"
#include "coop/planner/agreement.hpp"
#include "coop/planner/obstacles.hpp"
#include "coop/wire/authenticator.hpp"

namespace coop::wire {

inline constexpr std::uint16_t kMagic = 0x4F43;  // "CO" on the wire
inline constexpr std::uint8_t kVersion = 1;

enum class MessageType : std::uint8_t { kProposal = 1, kAgreement = 2 };

inline constexpr std::size_t kProposalBodyBytes = 78;
inline constexpr std::size_t kProposalBytes = kProposalBodyBytes + kTagBytes;
inline constexpr std::size_t kAgreementEntryBytes = 10;
inline constexpr std::size_t kObstacleBytes = 25;
inline constexpr std::size_t kAgreementBodyBytes =
    48 + kMaxRobots * kAgreementEntryBytes + kMaxObstacles * kObstacleBytes;
inline constexpr std::size_t kAgreementBytes = kAgreementBodyBytes + kTagBytes;
/// A receive buffer of this size holds any valid datagram plus one byte, so an
/// oversized datagram is seen as such.
inline constexpr std::size_t kMaxDatagramBytes = kAgreementBytes + 1;

static_assert(kProposalBytes < 100, "the paper's proposal is less than 100 bytes");
static_assert(kProposalBytes == 94, "proposal layout changed: update codec.hpp and the README");
static_assert(kAgreementBytes == 344, "agreement layout changed: update codec.hpp and the README");

/// Largest |coordinate| of a point of interest on the wire [m] (int16 millimetres).
inline constexpr float kMaxPoiCoordinate = 32.767f;
/// Accepted deviation of a unit quaternion's (or line direction's) norm from 1.
inline constexpr float kUnitTolerance = 1e-4f;

/// An object pose in float32: position [m] and unit quaternion (w, x, y, z).
struct WirePose {
  std::array<float, 3> p{0.0f, 0.0f, 0.0f};
  std::array<float, 4> q{1.0f, 0.0f, 0.0f, 0.0f};
};

template <typename Scalar>
WirePose toWirePose(const Transform<Scalar>& T) {
  const Quat<Scalar> q = quaternionFromRotation(T.R);
  WirePose out;
  for (int i = 0; i < 3; ++i) out.p[static_cast<std::size_t>(i)] = static_cast<float>(T.p(i));
  out.q = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
           static_cast<float>(q.z())};
  return out;
}

template <typename Scalar>
Transform<Scalar> fromWirePose(const WirePose& w) {
  Transform<Scalar> T;
  T.p = Vec3<Scalar>(Scalar(w.p[0]), Scalar(w.p[1]), Scalar(w.p[2]));
  T.R = rotationFromQuaternion(
      Quat<Scalar>(Scalar(w.q[0]), Scalar(w.q[1]), Scalar(w.q[2]), Scalar(w.q[3])));
  return T;
}

/// Robot status bits of a proposal.
namespace proposal_flags {
inline constexpr std::uint8_t kLocalOk = 1u << 0;      ///< LocalOptim returned kOk
inline constexpr std::uint8_t kHolding = 1u << 1;      ///< the robot holds (no fresh agreement)
inline constexpr std::uint8_t kLimitActive = 1u << 2;  ///< a joint limit shaped the plan
inline constexpr std::uint8_t kFault = 1u << 3;        ///< the robot's planner reported an error
inline constexpr std::uint8_t kAll = 0x0F;
}  // namespace proposal_flags

/// Robot -> hub: this robot's proposal T_obj_d0 for one of its cycles.
struct Proposal {
  std::uint8_t robot_id = 0;        ///< 1..255
  std::uint8_t flags = 0;           ///< proposal_flags
  std::uint32_t robot_session = 0;  ///< random per run of the robot node
  std::uint32_t cycle = 0;          ///< strictly increasing within a robot session, from 1
  std::uint64_t hub_session = 0;    ///< the hub session last heard of (0: none yet)
  std::uint32_t round_seen = 0;     ///< the latest agreement round accepted in that session
  WirePose w_T_obj_d0;              ///< the proposed object pose, world frame
  /// World-frame POIs (object, gripper, wrist, elbow) [m]; millimetres on the wire.
  std::array<std::array<float, 3>, 4> w_poi{};
};

/// Agreement status bits.
namespace agreement_flags {
inline constexpr std::uint8_t kOk = 1u << 0;       ///< every robot contributed: pose is their mean
inline constexpr std::uint8_t kHolding = 1u << 1;  ///< pose held from an earlier round
inline constexpr std::uint8_t kFault = 1u << 2;    ///< a robot is silent past its timeout
inline constexpr std::uint8_t kObstaclesStale = 1u << 3;  ///< the obstacle list is out of date
inline constexpr std::uint8_t kHasPose = 1u << 4;         ///< pose is valid (else: none agreed yet)
inline constexpr std::uint8_t kAll = 0x1F;
}  // namespace agreement_flags

/// Per-robot echo flags of an agreement entry.
namespace entry_flags {
inline constexpr std::uint8_t kContributed = 1u << 0;  ///< this cycle's proposal is in the mean
inline constexpr std::uint8_t kLive = 1u << 1;         ///< heard from within its timeout
inline constexpr std::uint8_t kAll = 0x03;
}  // namespace entry_flags

/// One robot the agreement answers: the robot session and cycle it echoes.
struct AgreementEntry {
  std::uint8_t robot_id = 0;
  std::uint8_t flags = 0;
  std::uint32_t robot_session = 0;
  std::uint32_t cycle = 0;
};

/// An obstacle in float32, world frame (the planner's Obstacle on the wire).
struct WireObstacle {
  ObstacleKind kind = ObstacleKind::kPoint;
  std::array<float, 3> p{0.0f, 0.0f, 0.0f};    ///< [m]
  std::array<float, 3> dir{0.0f, 0.0f, 1.0f};  ///< unit (lines)
};

/// Hub -> robots: the agreed object pose of one round.
struct Agreement {
  std::uint64_t hub_session = 0;  ///< random per run of the hub, never 0
  std::uint32_t round = 0;        ///< strictly increasing within the hub session
  std::uint8_t flags = 0;         ///< agreement_flags
  WirePose w_T_obj_d;             ///< the agreed object pose, world frame
  std::uint8_t entry_count = 0;
  std::array<AgreementEntry, kMaxRobots> entries{};
  std::uint8_t obstacle_count = 0;
  std::array<WireObstacle, kMaxObstacles> obstacles{};

  /// The entry of a robot, or nullptr.
  const AgreementEntry* entryFor(std::uint8_t robot_id) const {
    for (std::size_t i = 0; i < entry_count && i < kMaxRobots; ++i)
      if (entries[i].robot_id == robot_id) return &entries[i];
    return nullptr;
  }
};

template <typename Scalar>
Obstacle<Scalar> fromWireObstacle(const WireObstacle& w) {
  const Vec3<Scalar> p(Scalar(w.p[0]), Scalar(w.p[1]), Scalar(w.p[2]));
  const Vec3<Scalar> d(Scalar(w.dir[0]), Scalar(w.dir[1]), Scalar(w.dir[2]));
  return w.kind == ObstacleKind::kLine ? Obstacle<Scalar>::line(p, d) : Obstacle<Scalar>::point(p);
}

template <typename Scalar>
WireObstacle toWireObstacle(const Obstacle<Scalar>& o) {
  WireObstacle w;
  w.kind = o.kind;
  for (std::size_t i = 0; i < 3; ++i) {
    w.p[i] = static_cast<float>(o.p(static_cast<int>(i)));
    w.dir[i] = o.kind == ObstacleKind::kLine ? static_cast<float>(o.dir(static_cast<int>(i)))
                                             : (i == 2 ? 1.0f : 0.0f);
  }
  return w;
}

/// The obstacle list of an agreement as the planner's set (its validity was
/// checked by decodeAgreement).
template <typename Scalar>
ObstacleSet<Scalar, kMaxObstacles> obstaclesOf(const Agreement& a) {
  ObstacleSet<Scalar, kMaxObstacles> set;
  for (std::size_t i = 0; i < a.obstacle_count && i < kMaxObstacles; ++i)
    (void)set.push(fromWireObstacle<Scalar>(a.obstacles[i]));
  return set;
}

}  // namespace coop::wire
