#include "arm_model.hpp"

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/panda_model.hpp"
#include "coop/planner/agreement.hpp"
#include "sim_error.hpp"

namespace coop::sim {

const char* toString(ArmModel model) {
  return model == ArmModel::kIiwa14 ? Iiwa14Model::kName : PandaModel::kName;
}

const std::array<double, 7>& qdotMax(ArmModel model) {
  return model == ArmModel::kIiwa14 ? Iiwa14Model::kQdotMax : PandaModel::kQdotMax;
}

ArmModel armModelNamed(const std::string& name) {
  if (name == PandaModel::kName) return ArmModel::kPanda;
  if (name == Iiwa14Model::kName) return ArmModel::kIiwa14;
  throw SimError("unknown robot model \"" + name + "\" (known: " + PandaModel::kName + ", " +
                 Iiwa14Model::kName + ")");
}

std::vector<ArmModel> parseTeam(const std::string& list) {
  std::vector<ArmModel> team;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = list.find(',', from);
    team.push_back(armModelNamed(list.substr(from, comma - from)));
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (team.size() < 2 || team.size() > kMaxRobots)
    throw SimError("a team has 2 to " + std::to_string(kMaxRobots) + " robots, \"" + list +
                   "\" has " + std::to_string(team.size()));
  return team;
}

std::string teamName(const std::vector<ArmModel>& team) {
  std::string s;
  for (const ArmModel m : team) s += (s.empty() ? "" : ",") + std::string(toString(m));
  return s;
}

}  // namespace coop::sim
