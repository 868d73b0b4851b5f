// One LocalOptim of the paper's robot 1 on an installed coop: the status is
// ok, the planned joints are inside the Panda's limits, and the planned
// object pose is the goal (the object's pose at the ready pose).
#include <coop/planner.hpp>

#include <cstdio>

namespace {

int planOnce() {
  using namespace coop;
  std::array<RobotSetup<double>, kMaxRobots> team{};
  Transform<double> w_T_goal;
  paperTeam<double>(2, team, w_T_goal);
  Params<double> params = paperParams<double>();  // the paper preset
  static PlannerWorkspace<double> ws;
  static LocalResult<double> local;
  JointVector<double> q;
  for (int i = 0; i < PandaModel::kDof; ++i)
    q(i) = PandaModel::kQReady[static_cast<std::size_t>(i)];
  ObstacleSet<double> obstacles;
  const Status s = localOptim(team[0], params, ws, q, w_T_goal, obstacles, local);
  if (s != Status::kOk) return 1;
  for (int i = 0; i < PandaModel::kDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (!(local.q_d0(i) >= PandaModel::kQMin[k] && local.q_d0(i) <= PandaModel::kQMax[k])) return 2;
  }
  // The goal is the object's pose at the ready pose: the plan stays there.
  if (!((local.w_T_obj_d0.p - w_T_goal.p).norm() < 1e-3)) return 3;
  return 0;
}

}  // namespace

#ifdef COOP_CONSUMER_NO_MAIN
extern "C" int coopConsumerPlanOnce() { return planOnce(); }
#else
int main() {
  const int rc = planOnce();
  std::printf("consumer: LocalOptim %s\n", rc == 0 ? "ok, joints inside the limits" : "FAILED");
  return rc;
}
#endif
