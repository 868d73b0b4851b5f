#pragma once
// HubCore on a UDP socket: one thread, recvmmsg/sendmmsg, timeouts checked
// at least every 5 ms, counters logged every stats_interval_s. With a laser
// configured, its client runs in its own thread and the obstacle extraction
// in this one (LaserFeed); the status file is rewritten every
// status_interval_ms.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "coop/hub/config.hpp"
#include "coop/hub/hub_core.hpp"
#include "coop/hub/laser_feed.hpp"

namespace coop::hub {

class UdpHub {
 public:
  using Log = std::function<void(const std::string&)>;

  /// Loads the key (refusing a missing, short or group/world-readable file),
  /// binds the socket and writes port_file. Throws HubError.
  UdpHub(const HubConfig& config, Log log);
  ~UdpHub();
  UdpHub(const UdpHub&) = delete;
  UdpHub& operator=(const UdpHub&) = delete;

  /// Serves until stop becomes true; returns after logging the final counters.
  void run(const std::atomic<bool>& stop);

  std::uint16_t port() const { return port_; }
  HubCore& core() { return *core_; }
  /// The laser feed, or null when no laser is configured.
  const LaserFeed* laser() const { return laser_.get(); }

 private:
  struct Impl;
  HubConfig config_;
  Log log_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<HubCore> core_;
  std::unique_ptr<LaserFeed> laser_;
  std::FILE* round_log_ = nullptr;
};

/// Nanoseconds of CLOCK_MONOTONIC.
std::int64_t monotonicNs();

}  // namespace coop::hub
