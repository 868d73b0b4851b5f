// One fast LocalOptim and one fast GroupOptim call on the paper's set-up with an
// obstacle by the wrist, for callgrind (fast_solver_instructions.cmake): the
// fast solver always runs fast_iterations Newton iterations with every trial
// point evaluated, so this count is its worst case. Argument: a digit moves the
// obstacle by that many cm; "d" starts GroupOptim near a singularity instead
// (joint 4 at -0.4 rad, the agreement 5 cm away), where it takes the damped path.
// A second argument "iiwa14" runs the iiwa 14 instead of the Panda (its own
// paper set-up; the obstacle variants only).
#include <cstdio>
#include <cstring>
#include <type_traits>

#include "coop/planner.hpp"

namespace {

template <typename Model>
int run(int argc, char** argv) {
  using namespace coop;
  constexpr bool kPanda = std::is_same_v<Model, PandaModel>;
  std::array<RobotSetup<double>, kMaxRobots> robots{};
  Transform<double> w_T_obj;
  paperTeam<double, Model>(2, robots, w_T_obj);
  Params<double, Model> p;
  p.obstacle_law = ObstacleLaw::kSmooth;
  p.solver = Solver::kFast;
  const JointVector<double, Model> q = Params<double, Model>::readyPose();
  KinematicsData<double, Model> kin;
  forwardKinematics(kin, q);
  ObstacleSet<double> obstacles;
  const bool digit = argc > 1 && argv[1][0] >= '0' && argv[1][0] <= '9';
  const double dz = digit ? 0.10 + 0.01 * (argv[1][0] - '0') : 0.10;
  (void)obstacles.push(
      Obstacle<double>::point(robots[0].w_T_b.act(kin.frames[std::size_t(Model::kWristFrame)].p) +
                              Vec3<double>(0.05, 0.0, dz)));
  static PlannerWorkspace<double, Model> ws;
  LocalResult<double, Model> local;
  GroupResult<double, Model> group;
  const Status a = localOptim(robots[0], p, ws, q, w_T_obj, obstacles, local);
  Status b = Status::kOk;
  if (!kPanda && argc > 1 && !digit) {
    std::printf("variant %s is the Panda's only\n", argv[1]);
    return 2;
  }
  if constexpr (!kPanda) {
    b = groupOptim(robots[0], p, ws, q, local.w_T_obj_d0, obstacles, group);
  } else if (argc > 1 && argv[1][0] == 'd') {
    JointVector<double> q_stretched;
    q_stretched << 0.0, 0.5, 0.0, -0.4, 0.0, 1.0, 0.785;
    forwardKinematics(kin, q_stretched);
    Transform<double> agreed = robots[0].w_T_b * objectPose(kin, robots[0].ee_T_obj);
    agreed.p.x() += 0.05;
    b = groupOptim(robots[0], p, ws, q_stretched, agreed, ObstacleSet<double>(), group);
    std::printf("damped start: result damped %d\n", int(group.damped));
    if (!group.damped) return 1;
  } else {
    b = groupOptim(robots[0], p, ws, q, local.w_T_obj_d0, obstacles, group);
  }
  std::printf("local %s (%d iterations), group %s (%d iterations)\n", toString(a),
              local.convergence.steps, toString(b), group.convergence.steps);
  return a == Status::kOk && b == Status::kOk ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 2 && std::strcmp(argv[2], coop::Iiwa14Model::kName) == 0) {
    return run<coop::Iiwa14Model>(argc, argv);
  }
  return run<coop::PandaModel>(argc, argv);
}
