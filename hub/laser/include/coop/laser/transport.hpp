#pragma once
// Byte transports to a SCIP 2.0 sensor: TCP (UST-10LX, UTM-30LX-EW) and USB
// serial (URG-04LX, UTM-30LX over USB: a CDC-ACM tty). The decoder does not
// care which one delivers the bytes.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace coop::laser {

class Transport {
 public:
  virtual ~Transport() = default;
  /// Opens the connection. Throws LaserError on failure.
  virtual void open() = 0;
  virtual void close() = 0;
  virtual bool isOpen() const = 0;
  /// Writes all bytes. Throws LaserError (and closes) on failure.
  virtual void write(std::string_view bytes) = 0;
  /// Waits at most timeout_ms for bytes; returns how many were read (0 on a
  /// timeout). Throws LaserError (and closes) when the peer closed or on error.
  virtual std::size_t read(char* buffer, std::size_t size, int timeout_ms) = 0;
  /// Human-readable endpoint, e.g. "tcp:192.168.0.10:10940".
  virtual std::string describe() const = 0;
};

/// The Hokuyo Ethernet default: 192.168.0.10:10940.
inline constexpr const char* kDefaultSensorHost = "192.168.0.10";
inline constexpr std::uint16_t kDefaultSensorPort = 10940;
inline constexpr const char* kDefaultSerialDevice = "/dev/ttyACM0";

/// TCP client; host is an IPv4 address or a resolvable name.
std::unique_ptr<Transport> makeTcpTransport(const std::string& host, std::uint16_t port,
                                            int connect_timeout_ms = 1000);

/// Serial tty in raw 8N1 mode (termios) at baud (URG-04LX: 115200; USB CDC
/// devices ignore it).
std::unique_ptr<Transport> makeSerialTransport(const std::string& device, int baud = 115200);

/// From an endpoint string: "tcp:HOST[:PORT]", "serial:DEVICE[:BAUD]", a
/// path starting with '/' (serial), or "HOST[:PORT]" (TCP). Throws LaserError.
std::unique_ptr<Transport> makeTransport(const std::string& endpoint);

}  // namespace coop::laser
