#pragma once
// The node's two ports to its platform: a datagram transport to the hub and a
// monotonic clock. POSIX UDP and CLOCK_MONOTONIC implement them on Linux
// (coop/linux/udp_transport.hpp); memory_transport.hpp has deterministic
// in-memory ones for tests; a bare-metal port plugs in lwIP and a timer.

#include <cstddef>
#include <cstdint>

#include "coop/kinematics/status.hpp"

namespace coop::node {

/// A monotonic clock [ns]; never goes backwards.
class Clock {
 public:
  virtual std::int64_t nowNs() const = 0;

 protected:
  Clock() = default;
  Clock(const Clock&) = default;
  Clock& operator=(const Clock&) = default;
  ~Clock() = default;
};

/// An unreliable datagram channel to the hub (loss, duplication and reordering allowed).
class Transport {
 public:
  /// Sends one datagram; kInvalidArgument when it cannot be sent (the node carries on).
  virtual Status send(const std::uint8_t* data, std::size_t size) = 0;
  /// Waits at most timeout_ns for one datagram and copies it into buf; returns
  /// its length, at most capacity (a longer datagram is cut to capacity, so a
  /// buffer of wire::kMaxDatagramBytes makes it fail the size check), or 0
  /// when none arrived in time.
  virtual std::size_t receive(std::uint8_t* buf, std::size_t capacity, std::int64_t timeout_ns) = 0;

 protected:
  Transport() = default;
  Transport(const Transport&) = default;
  Transport& operator=(const Transport&) = default;
  ~Transport() = default;
};

}  // namespace coop::node
