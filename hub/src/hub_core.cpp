#include "coop/hub/hub_core.hpp"

#include <algorithm>
#include <climits>
#include <cstdio>
#include <sstream>

#include "coop/hub/hub_error.hpp"
#include "coop/planner/agreement.hpp"

namespace coop::hub {

namespace {
constexpr std::int64_t kNever = INT64_MIN / 2;
}

HubCore::HubCore(const HubConfig& config, const wire::Authenticator& auth, std::uint64_t session,
                 EventLog log, RoundLog round_log)
    : config_(config),
      auth_(&auth),
      session_(session),
      log_(std::move(log)),
      round_log_(std::move(round_log)),
      // 64 addresses: far more than a team (at most kMaxRobots) ever uses.
      join_limiter_(config.join_reply_rate_hz, config.join_reply_burst, 64) {
  if (session_ == 0) throw HubError("hub session id must not be 0");
  if (config_.robots.size() < 2 || config_.robots.size() > kMaxRobots)
    throw HubError("robots: between 2 and " + std::to_string(kMaxRobots) + " robot ids needed");
  for (std::uint8_t id : config_.robots) {
    if (id == 0) throw HubError("robots: id 0 is reserved");
    if (find(id) != nullptr) throw HubError("robots: id " + std::to_string(id) + " repeated");
    Robot r;
    r.id = id;
    r.last_heard_ns = kNever;
    robots_.push_back(r);
  }
  // A laser-fed hub starts stale: nothing is known about obstacles until the
  // first scans are in (the laser feed clears it).
  setObstacles(config_.obstacles, config_.obstacles_stale || config_.hold_when_obstacles_stale);
}

HubCore::Robot* HubCore::find(std::uint8_t id) {
  for (Robot& r : robots_)
    if (r.id == id) return &r;
  return nullptr;
}

void HubCore::event(const std::string& line) const {
  if (log_) log_(line);
}

void HubCore::setObstacles(const std::vector<Obstacle<double>>& w_obstacles, bool stale) {
  obstacle_count_ = 0;
  for (const Obstacle<double>& o : w_obstacles) {
    if (obstacle_count_ >= kMaxObstacles) break;
    if (!o.isValid()) continue;
    obstacles_[obstacle_count_++] = wire::toWireObstacle(o);
  }
  obstacles_stale_ = stale;
}

wire::DropReason HubCore::freshness(const wire::Proposal& p, const Robot& r) const {
  if (p.hub_session != session_) return wire::DropReason::kStale;
  if (p.round_seen > round_ || round_ - p.round_seen > config_.max_round_lag)
    return wire::DropReason::kStale;
  if (r.bound && p.robot_session == r.session) {
    if (p.cycle == r.last_cycle) return wire::DropReason::kDuplicate;
    if (p.cycle < r.last_cycle) return wire::DropReason::kStale;
    return wire::DropReason::kNone;
  }
  // A new robot session (the robot restarted) binds only with a round that the
  // previous binding never echoed: a replay of the earlier run cannot rebind.
  if (r.bound && p.round_seen <= r.last_round_echo) return wire::DropReason::kStale;
  return wire::DropReason::kNone;
}

bool HubCore::needsJoinReply(const wire::Proposal& p) const {
  // A robot that does not know this session, or whose round is too old to be
  // fresh, learns the current session and round from a reply addressed to it.
  return p.hub_session != session_ || p.round_seen > round_ ||
         round_ - p.round_seen > config_.max_round_lag;
}

void HubCore::startClock(std::int64_t now_ns) {
  if (started_) return;
  // Every robot gets one timeout from the hub's start to show up; until then
  // rounds wait for it as for any live robot.
  started_ = true;
  for (Robot& r : robots_) {
    r.live = true;
    r.last_heard_ns = now_ns;
  }
}

void HubCore::onDatagram(const std::uint8_t* data, std::size_t size, const Endpoint& from,
                         std::int64_t now_ns, std::vector<Outgoing>& out) {
  startClock(now_ns);
  wire::Proposal p;
  wire::DropReason reason = wire::decodeProposal(data, size, *auth_, p);
  Robot* robot = nullptr;
  if (reason == wire::DropReason::kNone) {
    robot = find(p.robot_id);
    if (robot == nullptr) reason = wire::DropReason::kUnknownRobot;
  }
  if (reason == wire::DropReason::kNone) reason = freshness(p, *robot);
  if (reason != wire::DropReason::kNone) {
    stats_.drops.count(reason);
    const auto i = static_cast<std::size_t>(reason);
    if (!drop_logged_[i]) {
      drop_logged_[i] = true;
      event(std::string("drop reason=") + wire::toString(reason) + " from=" + from.str() +
            " (further drops of this reason only counted until the next stats line)");
    }
    if (robot != nullptr && reason == wire::DropReason::kStale && needsJoinReply(p)) {
      if (!join_limiter_.allow(from, now_ns)) {
        ++stats_.join_replies_limited;
        return;
      }
      wire::Agreement a = makeAgreement(0);
      a.entry_count = 1;
      a.entries[0] = wire::AgreementEntry{p.robot_id, 0, p.robot_session, p.cycle};
      ++stats_.join_replies;
      send(a, from, out);
    }
    return;
  }

  if (!robot->bound || robot->session != p.robot_session) {
    event("robot " + std::to_string(p.robot_id) + " bound session=" +
          std::to_string(p.robot_session) + " cycle=" + std::to_string(p.cycle) +
          " from=" + from.str() + (robot->bound ? " (robot restarted)" : ""));
  }
  if (!robot->live && robot->bound && robot->session == p.robot_session)
    event("robot " + std::to_string(p.robot_id) +
          " back after silence, cycle=" + std::to_string(p.cycle));
  robot->bound = true;
  robot->session = p.robot_session;
  robot->last_cycle = p.cycle;
  robot->last_round_echo = p.round_seen;
  robot->last_heard_ns = now_ns;
  robot->live = true;
  robot->has_new = true;
  robot->address = from;
  robot->latest = p;
  ++stats_.proposals;
  tryCompleteRound(now_ns, out);
}

std::int64_t HubCore::nextDeadlineNs() const {
  std::int64_t next = INT64_MAX;
  for (const Robot& r : robots_)
    if (r.live) next = std::min(next, r.last_heard_ns + config_.robot_timeout_ns + 1);
  return next;
}

void HubCore::tick(std::int64_t now_ns, std::vector<Outgoing>& out) {
  startClock(now_ns);
  bool changed = false;
  for (Robot& r : robots_) {
    if (r.live && now_ns - r.last_heard_ns > config_.robot_timeout_ns) {
      r.live = false;
      r.has_new = false;
      ++stats_.timeouts;
      changed = true;
      event("robot " + std::to_string(r.id) + (r.bound ? " silent" : " not seen") +
            " for more than " + std::to_string(config_.robot_timeout_ns / 1000000) +
            " ms: fault, holding the last agreed pose");
    }
  }
  if (changed) tryCompleteRound(now_ns, out);
}

void HubCore::tryCompleteRound(std::int64_t /*now_ns*/, std::vector<Outgoing>& out) {
  std::size_t live = 0;
  for (const Robot& r : robots_) {
    if (!r.live) continue;
    ++live;
    if (!r.has_new) return;  // a live robot's proposal for this round is still due
  }
  if (live == 0) return;
  const bool all_live = live == robots_.size();
  // Stale obstacles (the laser is down or not ready) hold the team as a
  // silent robot does: moving on an outdated obstacle list is not safe.
  const bool stale_hold = config_.hold_when_obstacles_stale && obstacles_stale_;
  if (stale_hold && !stale_hold_)
    event("obstacles stale: fault, holding the last agreed pose until the laser is back");
  if (!stale_hold && stale_hold_) event("obstacles fresh again");
  stale_hold_ = stale_hold;
  std::uint8_t flags = 0;
  if (stale_hold) {
    flags = wire::agreement_flags::kHolding | wire::agreement_flags::kFault;
    ++stats_.rounds_stale;
  } else if (all_live) {
    PoseSet<double, kMaxRobots> set;
    for (const Robot& r : robots_) (void)set.push(wire::fromWirePose<double>(r.latest.w_T_obj_d0));
    Transform<double> mean;
    const Status s = agreeOnObjectPose(set, mean);
    if (s == Status::kOk) {
      pose_ = wire::toWirePose(mean);
      has_pose_ = true;
      flags = wire::agreement_flags::kOk;
    } else {
      ++stats_.mean_failures;
      event(std::string("mean failed (") + toString(s) + "): holding the last agreed pose");
      flags = wire::agreement_flags::kHolding;
    }
  } else {
    flags = wire::agreement_flags::kHolding | wire::agreement_flags::kFault;
  }
  const bool fault = !all_live || stale_hold;
  if (all_live && robots_missing_)
    event(stale_hold ? "all robots back (still holding: obstacles stale)"
                     : "all robots back: fault cleared, averaging again");
  if (!all_live && !robots_missing_) {
    std::string missing;
    for (const Robot& r : robots_)
      if (!r.live) missing += " " + std::to_string(r.id);
    event("fault: holding the last agreed pose; robots not live:" + missing);
  }
  robots_missing_ = !all_live;
  faulted_ = fault;

  wire::Agreement a = makeAgreement(flags);
  last_round_flags_ = a.flags;
  for (const Robot& r : robots_) {
    if (!r.bound) continue;
    wire::AgreementEntry& e = a.entries[a.entry_count++];
    e.robot_id = r.id;
    e.robot_session = r.session;
    e.cycle = r.last_cycle;
    e.flags =
        static_cast<std::uint8_t>((r.live ? wire::entry_flags::kLive : 0) |
                                  (r.live && r.has_new ? wire::entry_flags::kContributed : 0));
  }
  ++stats_.rounds;
  if ((flags & wire::agreement_flags::kOk) != 0)
    ++stats_.rounds_ok;
  else
    ++stats_.rounds_holding;
  // Encoded and tagged once; every robot gets the same bytes.
  const std::size_t first = out.size();
  bool encoded = false;
  for (Robot& r : robots_) {
    if (r.live && r.bound) {
      if (!encoded) {
        send(a, r.address, out);
        encoded = out.size() > first;
      } else {
        out.push_back(out[first]);
        out.back().to = r.address;
      }
    }
    r.has_new = false;
  }
}

wire::Agreement HubCore::makeAgreement(std::uint8_t flags) {
  wire::Agreement a;
  a.hub_session = session_;
  a.round = ++round_;
  a.flags = flags;
  if (has_pose_) {
    a.flags |= wire::agreement_flags::kHasPose;
    a.w_T_obj_d = pose_;
  }
  if (faulted_) a.flags |= wire::agreement_flags::kFault | wire::agreement_flags::kHolding;
  if (obstacles_stale_) a.flags |= wire::agreement_flags::kObstaclesStale;
  // Every agreement sent while the laser is stale says the team holds, join
  // replies included.
  if (obstacles_stale_ && config_.hold_when_obstacles_stale)
    a.flags |= wire::agreement_flags::kHolding | wire::agreement_flags::kFault;
  a.obstacle_count = obstacle_count_;
  a.obstacles = obstacles_;
  return a;
}

void HubCore::send(const wire::Agreement& a, const Endpoint& to, std::vector<Outgoing>& out) {
  Outgoing o;
  o.to = to;
  std::size_t n = 0;
  if (wire::encodeAgreement(a, *auth_, o.bytes.data(), o.bytes.size(), n) != Status::kOk) {
    event("internal: could not encode round " + std::to_string(a.round));
    return;
  }
  if (round_log_) round_log_(a);
  out.push_back(o);
}

std::vector<HubCore::RobotView> HubCore::robotViews() const {
  std::vector<RobotView> out;
  out.reserve(robots_.size());
  for (const Robot& r : robots_) {
    RobotView v;
    v.id = r.id;
    v.bound = r.bound;
    v.live = r.live;
    v.last_heard_ns = r.last_heard_ns;
    v.latest = r.latest;
    out.push_back(v);
  }
  return out;
}

void HubCore::rearmDropLog() { drop_logged_.fill(false); }

std::string HubCore::statsLine() const {
  std::ostringstream s;
  std::size_t live = 0;
  for (const Robot& r : robots_) live += r.live ? 1 : 0;
  s << "stats rounds=" << stats_.rounds << " ok=" << stats_.rounds_ok
    << " holding=" << stats_.rounds_holding << " proposals=" << stats_.proposals
    << " join_replies=" << stats_.join_replies
    << " join_replies_limited=" << stats_.join_replies_limited << " timeouts=" << stats_.timeouts
    << " live=" << live << "/" << robots_.size() << " fault=" << (faulted_ ? 1 : 0)
    << " stale_rounds=" << stats_.rounds_stale << " drops=" << stats_.drops.total();
  for (std::size_t i = 1; i < wire::kDropReasonCount; ++i) {
    const auto r = static_cast<wire::DropReason>(i);
    if (stats_.drops[r] > 0) s << " " << wire::toString(r) << "=" << stats_.drops[r];
  }
  return s.str();
}

}  // namespace coop::hub
