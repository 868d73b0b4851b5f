#pragma once
// The one exception type of the simulator's edges (bad input, a model MuJoCo
// refuses, a process that cannot be started). coop-sim reports it and exits 2.

#include <stdexcept>
#include <string>

namespace coop::sim {

class SimError : public std::runtime_error {
 public:
  explicit SimError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace coop::sim
