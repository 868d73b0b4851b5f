#pragma once
// The robot side of the negotiation (the paper's Algorithm 2, lines 1-6, over
// a network), one cycle at a time:
//
//   LocalOptim -> send proposal -> wait for this cycle's agreement up to a
//   deadline -> GroupOptim under the agreed T_obj_d -> joint reference.
//
// When no fresh agreement arrives the node keeps running GroupOptim under the
// last agreed object pose (the grasp stays consistent with the other robots,
// which do the same) and reports kLate, then kHolding after the hold timeout.
// It never moves on its own LocalOptim result: local-only motion would load
// the object. Before the first agreement it holds the measured q.
//
// Heap-free: the node, its buffers and its last agreement live in the object.
//
// The Planner policy (see coop/node/planner_adapter.hpp for the real one):
//   using Scalar; using Joints;            // joint vector type
//   Status propose(const Joints& q_now, const Transform<Scalar>& w_T_goal,
//                  const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles,
//                  Transform<Scalar>& w_T_obj_d0, std::array<Vec3<Scalar>, 4>& w_poi,
//                  std::uint8_t& flags);  // proposal_flags::kLimitActive
//   Status follow(const Joints& q_now, const Transform<Scalar>& w_T_obj_d,
//                 const ObstacleSet<Scalar, kMaxObstacles>& w_obstacles, Joints& q_ref);

#include <array>
#include <cstddef>
#include <cstdint>

#include "coop/node/ports.hpp"
#include "coop/planner/obstacles.hpp"
#include "coop/wire/codec.hpp"

namespace coop::node {

struct NodeConfig {
  std::uint8_t robot_id = 1;
  /// A value this robot has never used before (random on Linux, a boot counter
  /// in non-volatile memory on bare metal): agreements echoing another session
  /// are replays from an earlier run of this robot.
  std::uint32_t robot_session = 1;
  /// How long a cycle waits for its agreement after sending the proposal [ns].
  std::int64_t agreement_deadline_ns = 2'000'000;
  /// After this long without a fresh agreement carrying a pose, report kHolding [ns].
  std::int64_t hold_timeout_ns = 50'000'000;
};

/// Where the cycle's object pose came from.
enum class CycleMode : std::uint8_t {
  kAgreed = 0,    ///< this cycle's agreement (the hub may itself be holding: see hub_flags)
  kLate,          ///< no agreement this cycle: last agreed pose, within the hold timeout
  kHolding,       ///< no fresh agreement for longer than the hold timeout: last agreed pose
  kWaiting,       ///< no pose agreed yet: the reference is the measured q
  kPlannerError,  ///< the planner failed: the reference is the measured q
};

constexpr const char* toString(CycleMode m) {
  switch (m) {
    case CycleMode::kAgreed:
      return "agreed";
    case CycleMode::kLate:
      return "late";
    case CycleMode::kHolding:
      return "holding";
    case CycleMode::kWaiting:
      return "waiting";
    case CycleMode::kPlannerError:
      return "planner_error";
  }
  return "unknown";
}

/// What one cycle did.
template <typename Scalar>
struct CycleReport {
  std::uint32_t cycle = 0;
  CycleMode mode = CycleMode::kWaiting;
  bool proposal_sent = false;
  Status local_status = Status::kOk;
  Status group_status = Status::kOk;
  Transform<Scalar> w_T_obj_d0;   ///< this cycle's proposal (when local_status is kOk)
  bool has_pose = false;          ///< w_T_obj_d below is valid
  Transform<Scalar> w_T_obj_d;    ///< the object pose GroupOptim ran under
  wire::WirePose w_T_obj_d_wire;  ///< the same, exactly as received
  std::uint64_t hub_session = 0;  ///< of the agreement that gave the pose
  std::uint32_t round = 0;        ///<   and its round
  std::uint8_t hub_flags = 0;     ///<   and its flags
  std::int64_t agreed_ns = 0;     ///< clock time this cycle's agreement was applied (kAgreed)
  std::int64_t sent_ns = 0;       ///< clock time the proposal was sent (runCycle)
};

template <typename Planner>
class RobotNode {
 public:
  using Scalar = typename Planner::Scalar;
  using Joints = typename Planner::Joints;
  using Obstacles = ObstacleSet<Scalar, kMaxObstacles>;

  RobotNode(const NodeConfig& config, const wire::Authenticator& auth, Planner& planner)
      : config_(config), auth_(&auth), planner_(&planner) {}

  /// Step 1: LocalOptim, then the proposal of a new cycle into out (size in
  /// `written`, 0 when LocalOptim failed and nothing is to be sent).
  CycleReport<Scalar> beginCycle(const Joints& q_now, const Transform<Scalar>& w_T_goal,
                                 std::uint8_t* out, std::size_t capacity, std::size_t& written) {
    written = 0;
    ++cycle_;
    agreed_this_cycle_ = false;
    CycleReport<Scalar> report;
    report.cycle = cycle_;
    std::array<Vec3<Scalar>, 4> w_poi{};
    std::uint8_t plan_flags = 0;
    report.local_status =
        planner_->propose(q_now, w_T_goal, obstacles_, report.w_T_obj_d0, w_poi, plan_flags);
    if (report.local_status != Status::kOk) return report;
    wire::Proposal p;
    p.robot_id = config_.robot_id;
    p.robot_session = config_.robot_session;
    p.cycle = cycle_;
    p.hub_session = hub_session_;
    p.round_seen = round_seen_;
    p.flags = static_cast<std::uint8_t>(wire::proposal_flags::kLocalOk |
                                        (plan_flags & wire::proposal_flags::kLimitActive));
    if (last_mode_ == CycleMode::kHolding) p.flags |= wire::proposal_flags::kHolding;
    if (last_mode_ == CycleMode::kPlannerError) p.flags |= wire::proposal_flags::kFault;
    p.w_T_obj_d0 = wire::toWirePose(report.w_T_obj_d0);
    for (std::size_t i = 0; i < 4; ++i)
      for (std::size_t k = 0; k < 3; ++k)
        p.w_poi[i][k] = static_cast<float>(w_poi[i](static_cast<int>(k)));
    report.local_status = wire::encodeProposal(p, *auth_, out, capacity, written);
    if (report.local_status != Status::kOk) written = 0;
    report.proposal_sent = written > 0;
    return report;
  }

  /// Step 2 (any number of times): a datagram from the transport. Applies it
  /// only if it is an authentic, well-formed agreement echoing this robot's
  /// session and current cycle; otherwise counts why it was dropped.
  wire::DropReason onDatagram(const std::uint8_t* data, std::size_t size, std::int64_t now_ns) {
    wire::Agreement a;
    wire::DropReason r = wire::decodeAgreement(data, size, *auth_, a);
    if (r == wire::DropReason::kNone) r = freshness(a);
    drops_.count(r);
    if (r != wire::DropReason::kNone) return r;
    agreed_this_cycle_ = true;
    ++accepted_;
    hub_session_ = a.hub_session;
    round_seen_ = a.round;
    last_flags_ = a.flags;
    obstacles_ = wire::obstaclesOf<Scalar>(a);
    if ((a.flags & wire::agreement_flags::kHasPose) != 0) {
      pose_ = a.w_T_obj_d;
      pose_session_ = a.hub_session;
      pose_round_ = a.round;
      has_pose_ = true;
      pose_fresh_this_cycle_ = true;
      last_pose_ns_ = now_ns;
    }
    return r;
  }

  /// True once this cycle's agreement has been applied.
  bool agreedThisCycle() const { return agreed_this_cycle_; }

  /// Step 3: GroupOptim under the agreed (or held) object pose; q_ref is the
  /// joint reference (q_now when there is no pose or the planner fails).
  void finishCycle(const Joints& q_now, std::int64_t now_ns, Joints& q_ref,
                   CycleReport<Scalar>& report) {
    q_ref = q_now;
    if (!has_pose_) {
      report.mode = CycleMode::kWaiting;
    } else {
      if (pose_fresh_this_cycle_) {
        report.mode = CycleMode::kAgreed;
        report.agreed_ns = last_pose_ns_;
      } else if (now_ns - last_pose_ns_ <= config_.hold_timeout_ns)
        report.mode = CycleMode::kLate;
      else
        report.mode = CycleMode::kHolding;
      report.has_pose = true;
      report.w_T_obj_d_wire = pose_;
      report.w_T_obj_d = wire::fromWirePose<Scalar>(pose_);
      report.hub_session = pose_session_;
      report.round = pose_round_;
      report.hub_flags = last_flags_;
      Joints q_out = q_now;
      report.group_status = planner_->follow(q_now, report.w_T_obj_d, obstacles_, q_out);
      if (report.group_status == Status::kOk)
        q_ref = q_out;
      else
        report.mode = CycleMode::kPlannerError;
    }
    pose_fresh_this_cycle_ = false;
    last_mode_ = report.mode;
  }

  /// One whole cycle over a transport: propose, wait until the agreement of
  /// this cycle arrives or the deadline passes, then plan under it.
  CycleReport<Scalar> runCycle(Transport& transport, const Clock& clock, const Joints& q_now,
                               const Transform<Scalar>& w_T_goal, Joints& q_ref) {
    std::size_t n = 0;
    CycleReport<Scalar> report = beginCycle(q_now, w_T_goal, buf_.data(), buf_.size(), n);
    if (n > 0) report.proposal_sent = transport.send(buf_.data(), n) == Status::kOk;
    report.sent_ns = clock.nowNs();
    const std::int64_t deadline = report.sent_ns + config_.agreement_deadline_ns;
    // Drain what is queued even when no proposal went out (stale datagrams are counted).
    for (;;) {
      const std::int64_t left = deadline - clock.nowNs();
      if (agreed_this_cycle_ || left <= 0) break;
      const std::size_t got = transport.receive(buf_.data(), buf_.size(), left);
      if (got > 0) (void)onDatagram(buf_.data(), got, clock.nowNs());
    }
    finishCycle(q_now, clock.nowNs(), q_ref, report);
    return report;
  }

  const wire::DropCounters& drops() const { return drops_; }
  std::uint64_t accepted() const { return accepted_; }
  std::uint32_t cycle() const { return cycle_; }
  std::uint64_t hubSession() const { return hub_session_; }
  const NodeConfig& config() const { return config_; }

 private:
  wire::DropReason freshness(const wire::Agreement& a) const {
    const wire::AgreementEntry* e = a.entryFor(config_.robot_id);
    if (e == nullptr) return wire::DropReason::kUnknownRobot;
    // Binding to this run of the robot and to its current cycle makes every
    // earlier datagram (this run or any earlier one, any hub run) stale.
    if (e->robot_session != config_.robot_session || e->cycle != cycle_ || cycle_ == 0)
      return wire::DropReason::kStale;
    if (agreed_this_cycle_) return wire::DropReason::kDuplicate;
    if (a.hub_session == hub_session_ && a.round <= round_seen_) return wire::DropReason::kStale;
    return wire::DropReason::kNone;
  }

  NodeConfig config_;
  const wire::Authenticator* auth_;
  Planner* planner_;
  std::array<std::uint8_t, wire::kMaxDatagramBytes> buf_{};

  std::uint32_t cycle_ = 0;
  bool agreed_this_cycle_ = false;
  std::uint64_t hub_session_ = 0;
  std::uint32_t round_seen_ = 0;
  std::uint8_t last_flags_ = 0;
  Obstacles obstacles_;

  bool has_pose_ = false;
  bool pose_fresh_this_cycle_ = false;
  wire::WirePose pose_;
  std::uint64_t pose_session_ = 0;
  std::uint32_t pose_round_ = 0;
  std::int64_t last_pose_ns_ = 0;
  CycleMode last_mode_ = CycleMode::kWaiting;

  wire::DropCounters drops_;
  std::uint64_t accepted_ = 0;
};

}  // namespace coop::node
