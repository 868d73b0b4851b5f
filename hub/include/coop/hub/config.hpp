#pragma once
// The hub's configuration file: one `key = value` per line, `#` starts a
// comment. Every key is documented in hub/README.md ("Configuration").

#include <cstdint>
#include <string>
#include <vector>

#include "coop/planner/agreement.hpp"
#include "coop/planner/obstacles.hpp"

namespace coop::hub {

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
};

/// Parses a configuration text; throws HubError naming the line on any error.
HubConfig parseConfig(const std::string& text);

/// Reads and parses a configuration file; throws HubError.
HubConfig loadConfig(const std::string& path);

}  // namespace coop::hub
