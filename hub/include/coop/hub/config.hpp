#pragma once
// The hub's configuration file: one `key = value` per line, `#` starts a
// comment. Every key is documented in hub/README.md ("Configuration").

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "coop/planner/agreement.hpp"
#include "coop/planner/obstacles.hpp"

namespace coop::hub {

/// The laser scanner the hub reads obstacles from (keys `laser_*`); see
/// hub/README.md ("The laser") and hub/laser/README.md for the meaning.
struct LaserSettings {
  std::string sensor;  ///< tcp:HOST[:PORT] or serial:DEVICE[:BAUD]; empty: no laser
  std::array<double, 3> mount_origin{0.478, 0.0, 1.2};  ///< scan centre in the world [m]
  std::array<double, 3> mount_forward{0.0, 0.0, -1.0};  ///< world direction of the front beam
  std::array<double, 3> mount_normal{0.0, 1.0, 0.0};    ///< scan-plane normal (sensor top)
  bool has_roi = false;                                 ///< region of interest given
  std::array<double, 3> roi_min{0.0, 0.0, 0.0};         ///< world box corner [m]
  std::array<double, 3> roi_max{0.0, 0.0, 0.0};         ///< world box corner [m]
  int background_scans = 20;          ///< scans learned as static background (0: none)
  double background_margin_m = 0.05;  ///< foreground: this much nearer than the background
  double body_radius_m = 0.12;        ///< self-filter radius around each POI-POI segment
  double object_radius_m = 0.12;      ///< self-filter radius around the object
  double stale_timeout_s = 0.3;       ///< no valid scan for longer: stale, the team holds
  int min_points = 3;                 ///< smaller clusters are noise
  double max_diameter_m = 0.25;       ///< larger clusters are not sticks
  double cluster_jump_m = 0.04;       ///< range jump that starts a new cluster
  double gate_m = 0.15;               ///< tracking association distance
  int confirm_scans = 3;              ///< hits before a track counts
  int max_missed = 3;                 ///< misses in a row before a track is dropped
  int max_obstacles = static_cast<int>(kMaxObstacles);  ///< tracks per agreement (<= 8)

  bool enabled() const { return !sensor.empty(); }
};

/// A robot's base position in the world: the first point of its body chain for
/// the laser self-filter (proposals carry the other POIs, not the base).
struct RobotBase {
  std::uint8_t id = 0;
  std::array<double, 3> p{0.0, 0.0, 0.0};  ///< [m]
};

struct HubConfig {
  std::string listen_address = "0.0.0.0";       ///< IPv4 address to bind
  std::uint16_t listen_port = 47800;            ///< UDP port (0: any free port, see port_file)
  std::vector<std::uint8_t> robots;             ///< robot ids, 2..kMaxRobots of them, each 1..255
  std::string key_file;                         ///< pre-shared key (64 hex digits, mode 0600)
  std::int64_t robot_timeout_ns = 100'000'000;  ///< silent longer than this: fault, hold
  std::uint32_t max_round_lag = 64;             ///< oldest round a fresh proposal may echo
  double stats_interval_s = 5.0;                ///< counters log period [s] (0: never)
  std::vector<Obstacle<double>> obstacles;      ///< static obstacles until the laser feeds them
  bool obstacles_stale = false;                 ///< flag the static list as stale
  std::string port_file;                        ///< if set, the bound port is written there
  std::string round_log;                        ///< if set, one CSV line per agreement sent
  LaserSettings laser;                          ///< the scanner (disabled by default)
  std::vector<RobotBase> robot_bases;           ///< base positions for the self-filter
  /// Stale obstacles hold the team as a silent robot does (set when a laser is
  /// configured; a static list flagged stale by `obstacles_stale` only flags).
  bool hold_when_obstacles_stale = false;
  std::string status_file;         ///< if set, a JSON status snapshot rewritten periodically
  double status_interval_s = 0.2;  ///< its period [s]
  /// Join replies (to addresses not authenticated in this session) per source
  /// address: at most join_reply_burst at once, join_reply_rate_hz after that
  /// (ReplyLimiter: the hub must not amplify forged traffic).
  double join_reply_rate_hz = 2.0;
  double join_reply_burst = 3.0;
};

/// Parses a configuration text; throws HubError naming the line on any error.
HubConfig parseConfig(const std::string& text);

/// Reads and parses a configuration file; throws HubError.
HubConfig loadConfig(const std::string& path);

}  // namespace coop::hub
