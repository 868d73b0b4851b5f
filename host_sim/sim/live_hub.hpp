#pragma once
// The hub of a simulated team: its configuration text (the same in both
// modes: lockstep parses it, live hands it to coop-hub) and, live, the
// coop-hub child process, which the hub-fault test kills and starts again
// on the same port.

#include <cstdint>
#include <memory>
#include <string>

#include "coop/laser/scan.hpp"
#include "team_model.hpp"

namespace coop::hub {
class ChildProcess;
}

namespace coop::sim {

/// The hub's configuration for the team (robots 1..n, their bases for the
/// self-filter, the laser at `mount` read from `sensor`, `key_file`, a port
/// of its own choice written to hub.port beside the file).
std::string simHubConfig(const TeamLayout& layout, const laser::ScanMount& mount,
                         const std::string& sensor, const std::string& key_file);

class LiveHub {
 public:
  /// program: the coop-hub executable; work_dir: where hub.conf, hub.port
  /// and hub.log go.
  LiveHub(std::string program, std::string work_dir);
  ~LiveHub();
  LiveHub(const LiveHub&) = delete;
  LiveHub& operator=(const LiveHub&) = delete;

  /// Starts coop-hub with this configuration and waits (4 s at most) for its
  /// port; throws SimError with its last log line when it does not come up.
  std::uint16_t start(const std::string& config_text);
  /// Starts it again on the port of the first start.
  void restart();
  void kill();  ///< SIGKILL, as a crash or a pulled power cable
  void stop();  ///< SIGTERM, then SIGKILL after 2 s

 private:
  std::string program_;
  std::string dir_;
  std::string config_;
  std::uint16_t port_ = 0;
  std::unique_ptr<hub::ChildProcess> child_;
};

}  // namespace coop::sim
