#pragma once
// The negotiation logic of the hub, without sockets: datagrams and time go in,
// agreements to send come out. Rounds, freshness, averaging (the shared
// coop::agreeOnObjectPose) and the fixed fault policy live here; udp_hub.hpp
// puts it on a socket. See hub/README.md for the protocol.
//
// A round completes when every live robot has sent a fresh proposal since the
// previous round. With every configured robot live the agreement is the mean
// of their latest proposals (flag ok); if any robot is silent for longer than
// the robot timeout, the hub holds the last agreed pose (flags holding, fault)
// for the live ones, and resumes averaging once every robot is back with a
// fresh proposal. With hold_when_obstacles_stale (a laser is configured), a
// stale obstacle list holds the team in the same way until it is fresh again.

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "coop/hub/config.hpp"
#include "coop/hub/endpoint.hpp"
#include "coop/hub/reply_limiter.hpp"
#include "coop/wire/codec.hpp"

namespace coop::hub {

/// One datagram to send.
struct Outgoing {
  Endpoint to;
  std::array<std::uint8_t, wire::kAgreementBytes> bytes{};
};

struct HubStats {
  std::uint64_t rounds = 0;          ///< agreements completed (all live robots in)
  std::uint64_t rounds_ok = 0;       ///<   of which averaged over every robot
  std::uint64_t rounds_holding = 0;  ///<   of which holding (fault or failed mean)
  std::uint64_t join_replies = 0;    ///< agreements sent to a robot not yet bound to this session
  std::uint64_t join_replies_limited = 0;  ///< join replies not sent: their source's rate limit
  std::uint64_t proposals = 0;       ///< fresh proposals accepted
  std::uint64_t timeouts = 0;        ///< times a robot went silent past its timeout
  std::uint64_t mean_failures = 0;   ///< rounds whose mean was ill defined (held instead)
  std::uint64_t rounds_stale = 0;    ///< rounds held because the obstacles were stale
  wire::DropCounters drops;
};

class HubCore {
 public:
  using EventLog = std::function<void(const std::string&)>;
  /// One line per sent agreement (the round log); may be empty.
  using RoundLog = std::function<void(const wire::Agreement&)>;

  /// session: this run's random id (never 0). Throws HubError on a bad robot list.
  HubCore(const HubConfig& config, const wire::Authenticator& auth, std::uint64_t session,
          EventLog log = {}, RoundLog round_log = {});

  /// A datagram from `from` at time now_ns; agreements to send are appended to out.
  void onDatagram(const std::uint8_t* data, std::size_t size, const Endpoint& from,
                  std::int64_t now_ns, std::vector<Outgoing>& out);

  /// Timeouts: call at nextDeadlineNs() at the latest. May complete a round
  /// (the remaining live robots no longer wait for the silent one).
  void tick(std::int64_t now_ns, std::vector<Outgoing>& out);
  /// When tick() next has work to do (a live robot's timeout) [ns]; INT64_MAX if never.
  std::int64_t nextDeadlineNs() const;

  /// The obstacle list sent with every agreement from now on (the laser, or the
  /// configuration), and whether it is stale. At most kMaxObstacles are sent;
  /// invalid ones are skipped. With config.hold_when_obstacles_stale, rounds
  /// completed while stale hold the last agreed pose (flags holding, fault,
  /// obstacles_stale), as for a silent robot.
  void setObstacles(const std::vector<Obstacle<double>>& w_obstacles, bool stale);

  /// A configured robot as the hub last heard it (for the laser self-filter
  /// and the status file).
  struct RobotView {
    std::uint8_t id = 0;
    bool bound = false;  ///< a fresh proposal was accepted in this hub session
    bool live = false;   ///< heard within the robot timeout
    std::int64_t last_heard_ns = 0;
    wire::Proposal latest;  ///< its latest accepted proposal (valid when bound)
  };
  std::vector<RobotView> robotViews() const;
  /// Flags of the last agreement of a completed round (0 before the first).
  std::uint8_t lastRoundFlags() const { return last_round_flags_; }
  bool obstaclesStale() const { return obstacles_stale_; }
  /// The obstacles sent with every agreement.
  std::vector<wire::WireObstacle> obstacles() const {
    return {obstacles_.begin(), obstacles_.begin() + obstacle_count_};
  }

  std::uint64_t session() const { return session_; }
  std::uint32_t round() const { return round_; }
  bool hasPose() const { return has_pose_; }
  const wire::WirePose& pose() const { return pose_; }
  bool faulted() const { return faulted_; }
  const HubStats& stats() const { return stats_; }
  /// "rounds=... ok=... drops(tag=...)" for the periodic counters line.
  std::string statsLine() const;
  /// Logs the next drop of each reason again (call after each stats line).
  void rearmDropLog();

 private:
  struct Robot {
    std::uint8_t id = 0;
    bool bound = false;                 ///< a fresh proposal was accepted this hub session
    std::uint32_t session = 0;          ///< robot session of the binding
    std::uint32_t last_cycle = 0;       ///< latest accepted cycle
    std::uint32_t last_round_echo = 0;  ///< latest round it echoed
    std::int64_t last_heard_ns = 0;
    bool live = false;
    bool has_new = false;  ///< a proposal newer than the last round's is waiting
    Endpoint address;      ///< where its last fresh proposal came from
    wire::Proposal latest;
  };

  wire::DropReason freshness(const wire::Proposal& p, const Robot& r) const;
  bool needsJoinReply(const wire::Proposal& p) const;
  void tryCompleteRound(std::int64_t now_ns, std::vector<Outgoing>& out);
  wire::Agreement makeAgreement(std::uint8_t flags);
  void send(const wire::Agreement& a, const Endpoint& to, std::vector<Outgoing>& out);
  Robot* find(std::uint8_t id);
  void event(const std::string& line) const;
  void startClock(std::int64_t now_ns);

  HubConfig config_;
  const wire::Authenticator* auth_;
  std::uint64_t session_;
  EventLog log_;
  RoundLog round_log_;
  std::vector<Robot> robots_;
  std::uint32_t round_ = 0;
  bool started_ = false;
  bool has_pose_ = false;
  wire::WirePose pose_;
  bool faulted_ = false;
  std::array<wire::WireObstacle, kMaxObstacles> obstacles_{};
  std::uint8_t obstacle_count_ = 0;
  bool obstacles_stale_ = false;
  bool stale_hold_ = false;      ///< the last round held because of stale obstacles
  bool robots_missing_ = false;  ///< the last round had a robot not live
  std::uint8_t last_round_flags_ = 0;
  ReplyLimiter join_limiter_;  ///< join replies per source address (no amplification)
  HubStats stats_;
  std::array<bool, wire::kDropReasonCount> drop_logged_{};  ///< first drop per reason is logged
};

}  // namespace coop::hub
