#pragma once
// The planners coop-robot can run. "hold" is a network test double: it
// proposes the object pose it measures and references the measured joints,
// so the arm never moves; the protocol tests use it where planning time would
// only slow them down. "coop" (the default) is the paper's LocalOptim /
// GroupOptim with the paper's parameters. Each runs for one arm model
// (--model): the Panda or the KUKA iiwa 14.

#include <array>
#include <cstdio>
#include <string>

#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/jacobian.hpp"
#include "coop/kinematics/panda_model.hpp"
#include "coop/kinematics/points_of_interest.hpp"
#include "coop/node/planner_adapter.hpp"
#include "coop/planner/obstacles.hpp"
#include "coop/planner/paper_setup.hpp"

namespace coop::linux_target {

struct RobotGeometry {
  Transform<double> w_T_b;     ///< the base in the world
  Transform<double> ee_T_obj;  ///< the grasp
};

/// World-frame POIs (object, gripper, wrist, elbow) at q.
template <typename Model>
std::array<Vec3<double>, 4> worldPois(const RobotGeometry& g, const JointVector<double, Model>& q) {
  KinematicsData<double, Model> data;
  forwardKinematics(data, q);
  std::array<Vec3<double>, 4> out{};
  for (std::size_t i = 0; i < kAllPois.size(); ++i)
    out[i] = g.w_T_b.act(poiPosition(data, g.ee_T_obj, kAllPois[i]));
  return out;
}

template <typename Model>
struct HoldPlanner {
  using Scalar = double;
  using Joints = JointVector<double, Model>;
  RobotGeometry g;

  Status propose(const Joints& q, const Transform<double>&,
                 const ObstacleSet<double, kMaxObstacles>&, Transform<double>& w_T_obj_d0,
                 std::array<Vec3<double>, 4>& w_poi, std::uint8_t& flags) {
    KinematicsData<double, Model> data;
    forwardKinematics(data, q);
    w_T_obj_d0 = g.w_T_b * objectPose(data, g.ee_T_obj);
    w_poi = worldPois<Model>(g, q);
    flags = 0;
    return Status::kOk;
  }
  Status follow(const Joints& q, const Transform<double>&,
                const ObstacleSet<double, kMaxObstacles>&, Joints& q_ref) {
    q_ref = q;
    return Status::kOk;
  }
};

inline constexpr const char* kDefaultPlanner = "coop";
#define COOP_ROBOT_PLANNER_HELP \
  "coop (LocalOptim/GroupOptim, default) or hold (network test double: never moves)"

inline constexpr const char* kDefaultModel = PandaModel::kName;
#define COOP_ROBOT_MODEL_HELP \
  "the arm: panda (Franka Emika Panda, default) or iiwa14 (KUKA LBR iiwa 14 R820)"

/// Calls f(Model{}) for the arm model named `name` (a model's kName); 2 for
/// an unknown name.
template <typename F>
int withModel(const std::string& name, F&& f) {
  if (name == PandaModel::kName) return f(PandaModel{});
  if (name == Iiwa14Model::kName) return f(Iiwa14Model{});
  std::fprintf(stderr, "coop-robot: unknown model '%s'\n", name.c_str());
  return 2;
}

/// b_T_ee of the arm model named `name` at its ready pose; false for an
/// unknown name. For the paper's set-up of a mixed team (--team-models).
inline bool readyTcpOf(const std::string& name, Transform<double>& b_T_ee) {
  return withModel(name, [&](auto model) {
           b_T_ee = readyTcp<double, decltype(model)>();
           return 0;
         }) == 0;
}

/// The coop planner's preset when --preset is not given.
inline constexpr const char* kDefaultPreset = "default";

/// Calls f(planner) with the planner named `name` for Model, its parameters
/// Params{} or, with paper_preset, paperParams() (the paper's law and 500-step
/// Euler loop); q_mpb the model's. horizon_s > 0 replaces the planning
/// horizon T_itr; period_s is the cycle period, which bounds the reference's
/// self-motion per cycle. 2 for an unknown name.
template <typename Model, typename F>
int withPlanner(const std::string& name, bool paper_preset, const RobotGeometry& g,
                double horizon_s, double period_s, F&& f) {
  if (name == "hold") {
    HoldPlanner<Model> p{g};
    return f(p);
  }
  if (name == "coop") {
    Params<double, Model> params =
        paper_preset ? paperParams<double, Model>() : Params<double, Model>{};
    if (horizon_s > 0) params.T_itr = horizon_s;
    params.reference_period = period_s;
    // Large (workspace and results): static storage, not the stack.
    static node::CoopPlanner<double, Model> p(RobotSetup<double>{g.w_T_b, g.ee_T_obj}, params);
    return f(p);
  }
  std::fprintf(stderr, "coop-robot: unknown planner '%s'\n", name.c_str());
  return 2;
}

}  // namespace coop::linux_target
