#pragma once
// The node's ports on Linux: a UDP socket connected to the hub (POSIX, IPv4)
// and CLOCK_MONOTONIC. Heap-free, no exceptions: errors are Status values.

#include <cstdint>

#include "coop/node/ports.hpp"

namespace coop::linux_target {

class MonotonicClock final : public node::Clock {
 public:
  std::int64_t nowNs() const override;
};

class UdpTransport final : public node::Transport {
 public:
  UdpTransport() = default;
  ~UdpTransport();
  UdpTransport(const UdpTransport&) = delete;
  UdpTransport& operator=(const UdpTransport&) = delete;

  /// Opens a socket on an ephemeral local port and connects it to host:port
  /// (dotted IPv4). kInvalidArgument on a bad address or a socket error.
  Status open(const char* host, std::uint16_t port);
  bool isOpen() const { return fd_ >= 0; }
  /// The local (ephemeral) port, 0 when not open.
  std::uint16_t localPort() const;
  /// The socket, for callers that wait on several transports at once (poll).
  int fd() const { return fd_; }

  Status send(const std::uint8_t* data, std::size_t size) override;
  std::size_t receive(std::uint8_t* buf, std::size_t capacity, std::int64_t timeout_ns) override;

 private:
  int fd_ = -1;
};

}  // namespace coop::linux_target
