#pragma once
// HubCore on a UDP socket: one thread, poll + recvmmsg/sendmmsg, timeouts
// checked every millisecond, counters logged every stats_interval_s.

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>

#include "coop/hub/config.hpp"
#include "coop/hub/hub_core.hpp"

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

 private:
  struct Impl;
  HubConfig config_;
  Log log_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::unique_ptr<Impl> impl_;
  std::unique_ptr<HubCore> core_;
  std::FILE* round_log_ = nullptr;
};

/// Nanoseconds of CLOCK_MONOTONIC.
std::int64_t monotonicNs();

}  // namespace coop::hub
