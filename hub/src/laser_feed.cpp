#include "coop/hub/laser_feed.hpp"

#include <algorithm>
#include <cmath>

#include "coop/hub/hub_error.hpp"
#include "coop/laser/error.hpp"
#include "coop/laser/transport.hpp"

namespace coop::hub {

namespace {

laser::Vec3d vec(const std::array<double, 3>& a) { return laser::Vec3d(a[0], a[1], a[2]); }

}  // namespace

laser::ExtractorConfig extractorConfig(const LaserSettings& s) {
  const laser::Vec3d normal = vec(s.mount_normal);
  const laser::Vec3d forward = vec(s.mount_forward);
  if (normal.norm() < 1e-9) throw HubError("laser_mount_normal must not be zero");
  if (forward.cross(normal).norm() < 1e-6 * forward.norm() * normal.norm() || forward.norm() < 1e-9)
    throw HubError("laser_mount_forward must not be zero or parallel to laser_mount_normal");
  laser::ExtractorConfig c;
  c.mount = laser::ScanMount::fromAxes(vec(s.mount_origin), forward, normal);
  if (s.has_roi) {
    c.roi_min = vec(s.roi_min);
    c.roi_max = vec(s.roi_max);
  }
  c.background_scans = s.background_scans;
  c.background_margin_m = static_cast<float>(s.background_margin_m);
  c.body_radius_m = s.body_radius_m;
  c.object_radius_m = s.object_radius_m;
  c.min_points = s.min_points;
  c.max_diameter_m = s.max_diameter_m;
  c.cluster_jump_m = s.cluster_jump_m;
  c.gate_m = s.gate_m;
  c.confirm_scans = s.confirm_scans;
  c.max_missed = s.max_missed;
  return c;
}

std::vector<laser::RobotBody> robotBodies(const std::vector<HubCore::RobotView>& robots,
                                          const std::vector<RobotBase>& bases, bool& complete) {
  std::vector<laser::RobotBody> out;
  complete = true;
  for (const HubCore::RobotView& r : robots) {
    if (!r.bound) {
      complete = false;
      continue;
    }
    laser::RobotBody b;
    b.pois.reserve(5);
    for (const RobotBase& base : bases)
      if (base.id == r.id) b.pois.push_back(vec(base.p));
    // The proposal lists object, gripper, wrist, elbow; the chain runs from the base.
    for (std::size_t i = 4; i-- > 0;) {
      const auto& p = r.latest.w_poi[i];
      b.pois.emplace_back(p[0], p[1], p[2]);
    }
    out.push_back(std::move(b));
  }
  return out;
}

LaserFeed::LaserFeed(const LaserSettings& settings, const std::vector<RobotBase>& bases,
                     HubCore::EventLog log)
    : settings_(settings),
      bases_(bases),
      log_(std::move(log)),
      extractor_(extractorConfig(settings)) {
  laser::LaserClientConfig cc;
  cc.stale_timeout_s = settings_.stale_timeout_s;
  try {
    client_ = std::make_unique<laser::LaserClient>(laser::makeTransport(settings_.sensor), cc);
  } catch (const laser::LaserError& e) {
    throw HubError(std::string("laser_sensor: ") + e.what());
  }
}

LaserFeed::LaserFeed(const LaserSettings& settings, const std::vector<RobotBase>& bases,
                     HandedScans, HubCore::EventLog log)
    : settings_(settings),
      bases_(bases),
      log_(std::move(log)),
      extractor_(extractorConfig(settings)) {}

LaserFeed::~LaserFeed() { stop(); }

void LaserFeed::start() {
  if (client_) client_->start();
}

void LaserFeed::pushScan(const laser::Scan& scan) {
  scan_ = scan;
  handed_new_ = true;
  handed_time_s_ = scan.host_time_s;
  ++handed_count_;
}

laser::LaserClientStats LaserFeed::clientStats() const {
  if (client_) return client_->stats();
  laser::LaserClientStats st;
  st.scans = handed_count_;
  return st;
}

bool LaserFeed::streaming() const { return client_ ? client_->streaming() : handed_count_ > 0; }

void LaserFeed::stop() {
  if (client_) client_->stop();
}

void LaserFeed::update(HubCore& core, const std::vector<Obstacle<double>>& static_obstacles,
                       double now_s) {
  const bool was_stale = stale_;
  const std::string was_reason = reason_;
  bool new_scan = false;
  // Non-blocking: a newer scan than the last one taken, or nothing.
  const bool got = client_ ? client_->waitForScan(scan_, seq_, seq_, 0.0) : handed_new_;
  handed_new_ = false;
  if (got) {
    new_scan = true;
    bool complete = false;
    extractor_.setRobotBodies(robotBodies(core.robotViews(), bases_, complete));
    tracks_ = extractor_.update(scan_, scan_.host_time_s);
    if (!complete) {
      // A robot not yet heard of would show up as an obstacle: no tracks
      // until every body is known (they confirm afresh from then on).
      extractor_.resetTracks();
      tracks_.clear();
    }
    bodies_complete_ = complete;
    warm_scans_ = complete ? warm_scans_ + 1 : 0;
    const auto cap = static_cast<std::size_t>(std::max(0, settings_.max_obstacles));
    if (tracks_.size() > cap) tracks_.resize(cap);  // nearest to the robots first
  }
  const bool no_scan =
      client_ ? client_->isStale(now_s)
              : handed_count_ == 0 || now_s - handed_time_s_ > settings_.stale_timeout_s;
  if (no_scan) {
    reason_ = "no scan";
    if (warm_scans_ > 0) {
      // Tracks from before the outage are not continued across it: they
      // confirm afresh (warm-up below) once scans are back.
      extractor_.resetTracks();
      tracks_.clear();
    }
    warm_scans_ = 0;
  } else if (!extractor_.backgroundReady()) {
    reason_ = "learning background";
  } else if (!bodies_complete_) {
    reason_ = "robots not seen";
  } else if (warm_scans_ < settings_.confirm_scans) {
    // A stick in view needs confirm_scans scans to become a track: until
    // then an empty list would not mean "nothing there".
    reason_ = "confirming tracks";
  } else {
    reason_.clear();
  }
  stale_ = !reason_.empty();
  if (log_ && reason_ != was_reason)
    log_(stale_ ? "laser: obstacles stale (" + reason_ + ")"
                : "laser: obstacles fresh, " + std::to_string(tracks_.size()) + " tracked");
  if (applied_ && !new_scan && stale_ == was_stale) return;
  applied_ = true;
  // Stale: the last known list is kept (flagged), the team holds anyway.
  std::vector<Obstacle<double>> list = static_obstacles;
  for (const laser::TrackedObstacle& t : tracks_) list.push_back(t.obstacle());
  core.setObstacles(list, stale_);
}

}  // namespace coop::hub
