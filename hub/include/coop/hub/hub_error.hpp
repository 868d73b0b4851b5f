#pragma once
// The one exception type of the hub: thrown at its edges (configuration, key
// file, sockets) and caught in main, which prints it and exits non-zero.

#include <stdexcept>
#include <string>

namespace coop::hub {

class HubError : public std::runtime_error {
 public:
  explicit HubError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace coop::hub
