#pragma once
// Which arm a robot of the simulated team is: the kinematics library's model
// types by the names scenarios, flags and team files use (Model::kName).

#include <array>
#include <string>
#include <vector>

namespace coop::sim {

enum class ArmModel { kPanda, kIiwa14 };

/// "panda" or "iiwa14".
const char* toString(ArmModel model);

/// The model of that name; throws SimError naming the known ones otherwise.
ArmModel armModelNamed(const std::string& name);

/// A team as a comma-separated list of model names ("panda,iiwa14"): two
/// to kMaxRobots robots; throws SimError for an unknown name or a bad count.
std::vector<ArmModel> parseTeam(const std::string& list);

/// The model's joint speed limits [rad/s] (Model::kQdotMax).
const std::array<double, 7>& qdotMax(ArmModel model);

/// "panda,iiwa14".
std::string teamName(const std::vector<ArmModel>& team);

}  // namespace coop::sim
