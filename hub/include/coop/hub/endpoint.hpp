#pragma once
// An IPv4 UDP endpoint in host byte order.

#include <cstdint>
#include <string>

namespace coop::hub {

struct Endpoint {
  std::uint32_t address = 0;  ///< host order, e.g. 0x7F000001 = 127.0.0.1
  std::uint16_t port = 0;

  bool valid() const { return port != 0; }
  bool operator==(const Endpoint& o) const { return address == o.address && port == o.port; }
  bool operator!=(const Endpoint& o) const { return !(*this == o); }
  std::string str() const {
    return std::to_string(address >> 24) + "." + std::to_string((address >> 16) & 0xFF) + "." +
           std::to_string((address >> 8) & 0xFF) + "." + std::to_string(address & 0xFF) + ":" +
           std::to_string(port);
  }
};

}  // namespace coop::hub
