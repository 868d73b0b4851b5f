// One fast LocalOptim and one fast GroupOptim call on the paper's set-up with an
// obstacle by the wrist, for callgrind (fast_solver_instructions.cmake): the
// fast solver always runs fast_iterations Newton iterations with every trial
// point evaluated, so this count is its worst case.
#include <cstdio>

#include "coop/planner.hpp"

int main(int argc, char** argv) {
  using namespace coop;
  std::array<RobotSetup<double>, kMaxRobots> robots{};
  Transform<double> w_T_obj;
  paperTeam<double>(2, robots, w_T_obj);
  Params<double> p;
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.solver = Solver::kFast;
  const JointVector<double> q = Params<double>::readyPose();
  KinematicsData<double> kin;
  forwardKinematics(kin, q);
  ObstacleSet<double> obstacles;
  const double dz = argc > 1 ? 0.10 + 0.01 * (argv[1][0] - '0') : 0.10;
  (void)obstacles.push(Obstacle<double>::point(
      robots[0].w_T_b.act(kin.frames[std::size_t(PandaModel::kWristFrame)].p) +
      Vec3<double>(0.05, 0.0, dz)));
  static PlannerWorkspace<double> ws;
  LocalResult<double> local;
  GroupResult<double> group;
  const Status a = localOptim(robots[0], p, ws, q, w_T_obj, obstacles, local);
  const Status b = groupOptim(robots[0], p, ws, q, local.w_T_obj_d0, obstacles, group);
  std::printf("local %s (%d iterations), group %s (%d iterations)\n", toString(a),
              local.convergence.steps, toString(b), group.convergence.steps);
  return a == Status::kOk && b == Status::kOk ? 0 : 1;
}
