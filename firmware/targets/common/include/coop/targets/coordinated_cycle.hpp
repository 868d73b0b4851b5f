#pragma once
// One robot's coordinated planning cycle on the paper's set-up, as the target
// images run it and the host computes its reference: robot 1 plans alone
// (LocalOptim, Alg. 1), agrees with a fixed proposal of robot 2 (the mean
// pose), and plans again under that agreement (GroupOptim, Alg. 2).
// The scenarios differ as much as possible in what the planner sees (no
// obstacle, an obstacle at every POI, a near-singular arm, joints near their
// limits) so that the instruction counts show the cycle runs in constant time.

#include <array>
#include <cstddef>
#include <type_traits>

#include "coop/planner.hpp"
#include "coop/targets/paper_scenario.hpp"

namespace coop::targets {

enum class CycleScenario : std::uint8_t {
  kPaper = 0,           ///< ready pose, a vertical stick near robot 1's hand
  kNoObstacle,          ///< ready pose, nothing in the way
  kObstacleAtEveryPoi,  ///< 8 obstacles: a point and a line within r_obs of each POI
  kNearSingularity,     ///< arm almost stretched upright (elbow and wrist straight)
  kNearJointLimits,     ///< every joint within 0.05 rad of a limit
};
inline constexpr std::size_t kCycleScenarioCount = 5;
inline constexpr std::array<CycleScenario, kCycleScenarioCount> kAllCycleScenarios{
    CycleScenario::kPaper, CycleScenario::kNoObstacle, CycleScenario::kObstacleAtEveryPoi,
    CycleScenario::kNearSingularity, CycleScenario::kNearJointLimits};

constexpr const char* toString(CycleScenario s) {
  switch (s) {
    case CycleScenario::kPaper:
      return "paper_stick";
    case CycleScenario::kNoObstacle:
      return "no_obstacle";
    case CycleScenario::kObstacleAtEveryPoi:
      return "obstacle_at_every_poi";
    case CycleScenario::kNearSingularity:
      return "near_singularity";
    case CycleScenario::kNearJointLimits:
      return "near_joint_limits";
  }
  return "unknown";
}

/// Everything one cycle needs, sized at compile time: the planner objects the
/// memory proof counts as static RAM when they live in static storage.
template <typename Scalar, typename Model = PandaModel>
struct CycleState {
  Params<Scalar, Model> params{};
  RobotSetup<Scalar> setup{};
  PlannerWorkspace<Scalar, Model> workspace{};
  JointVector<Scalar, Model> q_now{};
  Transform<Scalar> w_T_goal{};
  ObstacleSet<Scalar, kMaxObstacles> w_obstacles{};
  PoseSet<Scalar, kRobotCount> proposals{};  // the team of two: 2 proposals
  LocalResult<Scalar, Model> local{};
  Transform<Scalar> w_T_obj_d{};
  GroupResult<Scalar, Model> group{};
};

/// Robot 2's proposal in every scenario: the goal moved 2 cm along world y,
/// 1 cm down and turned 0.1 rad about world z (a team mate that sees
/// something else), so that the agreement differs from robot 1's own plan.
template <typename Scalar, typename Model = PandaModel>
Transform<Scalar> fixedSecondProposal() {
  Transform<Scalar> t = initialObjectPose<Scalar, Model>();
  t.p += Vec3<Scalar>(Scalar(0), Scalar(0.02), Scalar(-0.01));
  t.R = rotZ<Scalar>(Scalar(0.1)) * t.R;
  return t;
}

/// The near_joint_limits start: every joint within 0.05 rad of a limit, the
/// upper one but for joints 3 and 7. The Panda keeps the values its reference
/// was computed with; another model sits 0.04 rad inside its own limits.
template <typename Scalar, typename Model>
JointVector<Scalar, Model> nearJointLimits() {
  JointVector<Scalar, Model> q;
  if constexpr (std::is_same_v<Model, PandaModel>) {
    q << Scalar(2.85), Scalar(1.72), Scalar(-2.85), Scalar(-0.11), Scalar(2.85), Scalar(3.71),
        Scalar(-2.85);
  } else {
    constexpr double kInside = 0.04;  // [rad]
    for (int i = 0; i < Model::kDof; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const bool lower = i == 2 || i == 6;
      q(i) = Scalar(lower ? Model::kQMin[k] + kInside : Model::kQMax[k] - kInside);
    }
  }
  return q;
}

/// Fills the inputs of robot 1's cycle for a scenario (planner scratch
/// untouched), with the planner's default preset.
template <typename Scalar, typename Model = PandaModel>
void prepareCycle(CycleScenario scenario, CycleState<Scalar, Model>& s) {
  s.params = Params<Scalar, Model>{};
  s.setup.w_T_b = robotBase<Scalar>(0);
  s.setup.ee_T_obj = grasp<Scalar, Model>(0);
  s.w_T_goal = initialObjectPose<Scalar, Model>();
  s.q_now = readyPose<Scalar, Model>();
  s.w_obstacles.clear();
  const Vec3<Scalar> up = Vec3<Scalar>::UnitZ();
  switch (scenario) {
    case CycleScenario::kPaper:
      // The paper's wooden stick: a vertical line 0.25 m from the hand.
      static_cast<void>(s.w_obstacles.push(
          Obstacle<Scalar>::line(Vec3<Scalar>(Scalar(0.35), Scalar(0.25), Scalar(0)), up)));
      break;
    case CycleScenario::kNoObstacle:
      break;
    case CycleScenario::kObstacleAtEveryPoi: {
      KinematicsData<Scalar, Model> data;
      forwardKinematics(data, s.q_now);
      for (const Poi poi : kAllPois) {
        const Vec3<Scalar> w_p = s.setup.w_T_b.act(poiPosition(data, s.setup.ee_T_obj, poi));
        static_cast<void>(s.w_obstacles.push(
            Obstacle<Scalar>::point(w_p + Vec3<Scalar>(Scalar(0.05), Scalar(0.1), Scalar(0.05)))));
        static_cast<void>(s.w_obstacles.push(Obstacle<Scalar>::line(
            w_p + Vec3<Scalar>(Scalar(-0.1), Scalar(-0.15), Scalar(0)), up)));
      }
      break;
    }
    case CycleScenario::kNearSingularity:
      s.q_now << Scalar(0), Scalar(0.02), Scalar(0), Scalar(-0.08), Scalar(0), Scalar(0.0),
          Scalar(0.785);
      break;
    case CycleScenario::kNearJointLimits:
      s.q_now = nearJointLimits<Scalar, Model>();
      break;
  }
  s.proposals.clear();
}

/// The status of each phase of one cycle.
struct CycleStatus {
  Status local = Status::kOk;
  Status agree = Status::kOk;
  Status group = Status::kOk;
  bool ok() const { return local == Status::kOk && agree == Status::kOk && group == Status::kOk; }
};

/// Runs LocalOptim, the agreement with fixedSecondProposal() and GroupOptim.
/// probe.begin()/probe.end() bracket each of the three phases (the target
/// images count instructions between them; the host passes a no-op).
template <typename Scalar, typename Model, typename Probe>
CycleStatus runCycle(CycleState<Scalar, Model>& s, Probe& probe) {
  CycleStatus st;
  probe.begin();
  st.local =
      localOptim(s.setup, s.params, s.workspace, s.q_now, s.w_T_goal, s.w_obstacles, s.local);
  probe.end();
  probe.begin();
  s.proposals.clear();
  static_cast<void>(s.proposals.push(s.local.w_T_obj_d0));
  static_cast<void>(s.proposals.push(fixedSecondProposal<Scalar, Model>()));
  st.agree = agreeOnObjectPose(s.proposals, s.w_T_obj_d);
  probe.end();
  probe.begin();
  st.group =
      groupOptim(s.setup, s.params, s.workspace, s.q_now, s.w_T_obj_d, s.w_obstacles, s.group);
  probe.end();
  return st;
}

/// Number of values flattenCycle writes.
template <typename Model = PandaModel>
constexpr std::size_t cycleValueCount() {
  return 2 * static_cast<std::size_t>(Model::kDof) + 2 * 12 + 2;
}

/// q_d0 [rad], w_T_obj_d0 (p, row-major R), w_T_obj_d (p, R), q_d [rad], then
/// LocalOptim's and GroupOptim's last |qdot| [rad/s].
template <typename Scalar, typename Model, typename Out>
void flattenCycle(const CycleState<Scalar, Model>& s, Out* values) {
  std::size_t k = 0;
  const auto pose = [&](const Transform<Scalar>& t) {
    for (int i = 0; i < 3; ++i) values[k++] = Out(t.p(i));
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) values[k++] = Out(t.R(r, c));
  };
  for (int i = 0; i < Model::kDof; ++i) values[k++] = Out(s.local.q_d0(i));
  pose(s.local.w_T_obj_d0);
  pose(s.w_T_obj_d);
  for (int i = 0; i < Model::kDof; ++i) values[k++] = Out(s.group.q_d(i));
  values[k++] = Out(s.local.convergence.last_qdot);
  values[k++] = Out(s.group.convergence.last_qdot);
}

/// Indices of the joint values (rad) among flattenCycle's values.
template <typename Model = PandaModel>
constexpr bool isJointValue(std::size_t index) {
  constexpr std::size_t kDof = static_cast<std::size_t>(Model::kDof);
  return index < kDof || (index >= kDof + 24 && index < 2 * kDof + 24);
}

/// Below this last |qdot| [rad/s] of both phases a reference cycle has
/// settled (double: 1e-6; float: 1e-2, the float solver's rounding floor):
/// its joints are the point the planner converges to, and a target
/// reproduces them to its tolerance. Above it the planner's own loop does not
/// settle there (near_singularity's damped fixed point, near_joint_limits:
/// CONVERGENCE.md (e)); the result is where a fixed amount of work stops, and
/// rounding moves it (measured: Cortex-M7 8e-6 rad, M4F float 0.38 rad from
/// the host's), so a target is held to the invariants there instead: every
/// phase ok, joints finite and inside the limits.
template <typename Scalar>
constexpr double settledQdot() {
  return sizeof(Scalar) >= sizeof(double) ? 1e-6 : 1e-2;
}

/// Whether value `index` of the flattened reference cycle `reference` is a
/// joint a target must reproduce: q_d0 where the reference's LocalOptim
/// settled, q_d where its LocalOptim and GroupOptim did (settledQdot).
template <typename Scalar, typename Model = PandaModel>
constexpr bool isSettledJointValue(std::size_t index, const double* reference) {
  constexpr std::size_t kLast = cycleValueCount<Model>() - 2;
  const bool local = reference[kLast] < settledQdot<Scalar>();
  const bool group = local && reference[kLast + 1] < settledQdot<Scalar>();
  return isJointValue<Model>(index) &&
         (index < static_cast<std::size_t>(Model::kDof) ? local : group);
}

}  // namespace coop::targets
