#pragma once
// The laser in the hub: a SCIP 2.0 client (its own thread: blocking reads and
// reconnects with back-off never stall the hub's UDP loop) and the scan ->
// obstacle extraction, which runs in the hub's thread on each new scan, with
// the robots' bodies taken from their latest proposals. update() hands the
// tracked sticks (line obstacles along the scan-plane normal) and their
// staleness to HubCore, which puts them into every agreement and holds the
// team while they are stale.
//
// The obstacle list is stale (and the team holds) while
//   - no valid scan arrived for longer than the stale timeout (sensor lost,
//     before the first scan),
//   - the background is still being learned (the first scans), or
//   - some configured robot has not yet sent a proposal (its body cannot be
//     filtered out, so its arm would show up as an obstacle), or
//   - fewer than confirm_scans scans were processed since the last of these
//     (a stick in view is not yet a confirmed track: an empty list would lie).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "coop/hub/config.hpp"
#include "coop/hub/hub_core.hpp"
#include "coop/laser/laser_client.hpp"
#include "coop/laser/obstacle_extractor.hpp"

namespace coop::hub {

/// The extractor's configuration from the hub's laser settings.
laser::ExtractorConfig extractorConfig(const LaserSettings& settings);

/// Each bound robot's body chain for the self-filter: base (when configured),
/// elbow, wrist, gripper, object, from its latest proposal [m, world].
/// complete is set when every configured robot has one.
std::vector<laser::RobotBody> robotBodies(const std::vector<HubCore::RobotView>& robots,
                                          const std::vector<RobotBase>& bases, bool& complete);

class LaserFeed {
 public:
  /// Opens nothing yet: start() starts the client thread. Throws HubError on
  /// a malformed sensor endpoint or mount pose.
  LaserFeed(const LaserSettings& settings, const std::vector<RobotBase>& bases,
            HubCore::EventLog log = {});
  /// Scans handed in with pushScan() instead of read from a sensor (the
  /// simulator's lockstep mode: the same extraction, tracking and staleness
  /// rules on simulated time). settings.sensor is not opened.
  struct HandedScans {};
  LaserFeed(const LaserSettings& settings, const std::vector<RobotBase>& bases, HandedScans,
            HubCore::EventLog log = {});
  ~LaserFeed();
  LaserFeed(const LaserFeed&) = delete;
  LaserFeed& operator=(const LaserFeed&) = delete;

  void start();
  void stop();

  /// HandedScans mode: the newest scan (its host_time_s on the caller's
  /// clock, the one update() is given); the next update() takes it.
  void pushScan(const laser::Scan& scan);

  /// Call often (every wake-up of the hub loop): takes the newest scan if
  /// there is one, extracts obstacles with the robots' current bodies and
  /// sets core's obstacle list (static ones from the configuration first,
  /// then the tracked sticks, at most max_obstacles of these) and staleness.
  /// now_s: steady-clock seconds (LaserClient::steadySecondsNow()).
  void update(HubCore& core, const std::vector<Obstacle<double>>& static_obstacles, double now_s);

  bool stale() const { return stale_; }
  /// Why it is stale: "" (fresh), "no scan", "learning background", "robots not
  /// seen", "confirming tracks".
  const std::string& staleReason() const { return reason_; }
  /// The confirmed tracks of the newest scan (at most max_obstacles).
  const std::vector<laser::TrackedObstacle>& tracks() const { return tracks_; }
  laser::LaserClientStats clientStats() const;
  bool streaming() const;
  bool backgroundReady() const { return extractor_.backgroundReady(); }
  const std::string& sensor() const { return settings_.sensor; }

 private:
  LaserSettings settings_;
  std::vector<RobotBase> bases_;
  HubCore::EventLog log_;
  std::unique_ptr<laser::LaserClient> client_;  ///< null in HandedScans mode
  bool handed_new_ = false;                     ///< HandedScans: a scan not yet taken
  double handed_time_s_ = 0.0;                  ///< HandedScans: time of the newest scan
  std::uint64_t handed_count_ = 0;
  laser::ObstacleExtractor extractor_;
  laser::Scan scan_;
  std::uint64_t seq_ = 0;
  bool bodies_complete_ = false;
  std::vector<laser::TrackedObstacle> tracks_;
  bool stale_ = true;
  bool applied_ = false;             ///< core has been given a list at least once
  int warm_scans_ = 0;               ///< scans with every body known since the last outage
  std::string reason_ = "starting";  ///< (so that the first update() logs the state)
};

}  // namespace coop::hub
