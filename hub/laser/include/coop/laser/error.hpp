#pragma once
// The one exception type of the laser library, thrown only at its edges
// (opening a transport, reading a scene file, bad command-line values).

#include <stdexcept>
#include <string>

namespace coop::laser {

class LaserError : public std::runtime_error {
 public:
  explicit LaserError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace coop::laser
