#pragma once
// The planner's entry points for the Panda in double and float, and for the
// iiwa 14 in double, are compiled once, in the coop::planner library
// (firmware/src/), instead of in every file that calls them: each instantiation is a large, fully
// unrolled fixed-size function that takes GCC minutes to optimise. Targets that link coop::planner
// see COOP_PLANNER_PRECOMPILED and the extern declarations below; targets that
// must compile the planner with their own flags (the no-heap tests with Eigen's
// runtime guard, the bare-metal images) link coop::firmware alone and
// instantiate it themselves.

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/panda_model.hpp"
#include "coop/planner/agreement.hpp"
#include "coop/planner/group_optim.hpp"
#include "coop/planner/local_optim.hpp"

// Declares (extern) or defines the instantiations of localOptim and
// groupOptim for one scalar and model (also the bare-metal images'
// planner_instances.hpp). The library defines each half in a file of its
// own (firmware/src/): one translation unit per entry point keeps each
// under 30 s of GCC, and the two halves compile in parallel.
#define COOP_LOCAL_OPTIM_INSTANCES(PREFIX, SCALAR, MODEL)                                        \
  PREFIX template Status localOptim<SCALAR, MODEL>(                                              \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, PlannerWorkspace<SCALAR, MODEL>&, \
      const JointVector<SCALAR, MODEL>&, const Transform<SCALAR>&,                               \
      const ObstacleSet<SCALAR, kMaxObstacles>&, LocalResult<SCALAR, MODEL>&);
#define COOP_GROUP_OPTIM_INSTANCES(PREFIX, SCALAR, MODEL)                                        \
  PREFIX template Status groupOptim<SCALAR, MODEL>(                                              \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, PlannerWorkspace<SCALAR, MODEL>&, \
      const JointVector<SCALAR, MODEL>&, const Transform<SCALAR>&,                               \
      const ObstacleSet<SCALAR, kMaxObstacles>&, GroupResult<SCALAR, MODEL>&);
#define COOP_PLANNER_INSTANCES(PREFIX, SCALAR, MODEL) \
  COOP_LOCAL_OPTIM_INSTANCES(PREFIX, SCALAR, MODEL)   \
  COOP_GROUP_OPTIM_INSTANCES(PREFIX, SCALAR, MODEL)

#if defined(COOP_PLANNER_PRECOMPILED)

// The solver internals that the tests call directly, in double: compiled
// once here too (each takes a test file tens of seconds to instantiate).
#define COOP_LOCAL_DETAIL_INSTANCES(PREFIX, SCALAR, MODEL)                                       \
  PREFIX template void prepare<SCALAR, MODEL>(                                                   \
      const Params<SCALAR, MODEL>&, const RobotSetup<SCALAR>&,                                   \
      const ObstacleSet<SCALAR, kMaxObstacles>&, PlannerWorkspace<SCALAR, MODEL>&);              \
  PREFIX template bool localSystem<SCALAR, MODEL>(                                               \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, PlannerWorkspace<SCALAR, MODEL>&, \
      const JointVector<SCALAR, MODEL>&, const Transform<SCALAR>&, int&, bool);                  \
  PREFIX template SCALAR potential<SCALAR, MODEL>(                                               \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, PlannerWorkspace<SCALAR, MODEL>&, \
      const JointVector<SCALAR, MODEL>&, const Transform<SCALAR>&, int, bool);
#define COOP_GROUP_DETAIL_INSTANCES(PREFIX, SCALAR, MODEL)                                        \
  PREFIX template bool restoreConstraint<SCALAR, MODEL>(                                          \
      const RobotSetup<SCALAR>&, PlannerWorkspace<SCALAR, MODEL>&, const Transform<SCALAR>&, int, \
      JointVector<SCALAR, MODEL>&, SCALAR);                                                       \
  PREFIX template SCALAR groupResidual<SCALAR, MODEL>(                                            \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, const Params<SCALAR, MODEL>&,      \
      PlannerWorkspace<SCALAR, MODEL>&, const JointVector<SCALAR, MODEL>&, const Vec6<SCALAR>&,   \
      const Transform<SCALAR>&, int&, Eigen::Matrix<SCALAR, MODEL::kDof + 6, 1>&);

// The agreement's pose mean (a 4x4 eigensolver) for a team's proposals,
// for the largest team and for a pair (the paper's team of two, which the
// targets' cycle uses): about 6 s of compile time per scalar in every file
// that agrees on a pose. Not split into a scalar-only solver function: that
// changed GCC's inlining in the whole M7 image and added 1.4 M instructions
// (9 %) to its cycle.
#define COOP_AGREEMENT_INSTANCES(PREFIX, SCALAR)                                          \
  PREFIX template Status poseMean<SCALAR, kMaxRobots>(const PoseSet<SCALAR, kMaxRobots>&, \
                                                      Transform<SCALAR>&);                \
  PREFIX template Status poseMean<SCALAR, 2>(const PoseSet<SCALAR, 2>&, Transform<SCALAR>&);

namespace coop {
COOP_AGREEMENT_INSTANCES(extern, double)
COOP_AGREEMENT_INSTANCES(extern, float)
COOP_PLANNER_INSTANCES(extern, double, PandaModel)
COOP_PLANNER_INSTANCES(extern, float, PandaModel)
COOP_PLANNER_INSTANCES(extern, double, Iiwa14Model)
namespace detail {
COOP_LOCAL_DETAIL_INSTANCES(extern, double, PandaModel)
COOP_GROUP_DETAIL_INSTANCES(extern, double, PandaModel)
// prepare and potential, which GroupOptim calls too, compiled once with
// localOptim for every scalar and model (not again in the groupOptim file).
COOP_LOCAL_DETAIL_INSTANCES(extern, float, PandaModel)
COOP_LOCAL_DETAIL_INSTANCES(extern, double, Iiwa14Model)
}  // namespace detail
}  // namespace coop

#endif
