#pragma once
// The arm models a host tool can declare per robot ("model": "panda" or
// "iiwa14"), and the one place that turns the runtime name into the
// compile-time model type the planner templates take.

#include <cstdint>
#include <string>

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/panda_model.hpp"

namespace coop::tools {

enum class ArmModel : std::uint8_t { kPanda = 0, kIiwa14 = 1 };

/// "panda, iiwa14": for error messages.
inline constexpr const char* kArmModelNames = "\"panda\", \"iiwa14\"";

/// The model named `name`; false when there is none.
inline bool armModelFromName(const std::string& name, ArmModel& out) {
  if (name == PandaModel::kName) {
    out = ArmModel::kPanda;
    return true;
  }
  if (name == Iiwa14Model::kName) {
    out = ArmModel::kIiwa14;
    return true;
  }
  return false;
}

/// Calls f(Model{}) with the model type of `model`, returning what f returns.
template <typename F>
decltype(auto) withArmModel(ArmModel model, F&& f) {
  if (model == ArmModel::kIiwa14) return f(Iiwa14Model{});
  return f(PandaModel{});
}

}  // namespace coop::tools
