#pragma once
// The planner's entry points for the Panda in double and float are compiled
// once, in the coop::planner library (firmware/src/), instead of in every file
// that calls them: each instantiation is a large, fully unrolled fixed-size
// function that takes GCC minutes to optimise. Targets that link coop::planner
// see COOP_PLANNER_PRECOMPILED and the extern declarations below; targets that
// must compile the planner with their own flags (the no-heap tests with Eigen's
// runtime guard, the bare-metal images) link coop::firmware alone and
// instantiate it themselves.

#include "coop/kinematics/panda_model.hpp"
#include "coop/planner/group_optim.hpp"
#include "coop/planner/local_optim.hpp"

#if defined(COOP_PLANNER_PRECOMPILED)

// Declares (extern) or defines the instantiations of localOptim and
// groupOptim for one scalar and model.
#define COOP_PLANNER_INSTANCES(PREFIX, SCALAR, MODEL)                                            \
  PREFIX template Status localOptim<SCALAR, MODEL>(                                              \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, PlannerWorkspace<SCALAR, MODEL>&, \
      const JointVector<SCALAR, MODEL>&, const Transform<SCALAR>&,                               \
      const ObstacleSet<SCALAR, kMaxObstacles>&, LocalResult<SCALAR, MODEL>&);                   \
  PREFIX template Status groupOptim<SCALAR, MODEL>(                                              \
      const RobotSetup<SCALAR>&, const Params<SCALAR, MODEL>&, PlannerWorkspace<SCALAR, MODEL>&, \
      const JointVector<SCALAR, MODEL>&, const Transform<SCALAR>&,                               \
      const ObstacleSet<SCALAR, kMaxObstacles>&, GroupResult<SCALAR, MODEL>&);

namespace coop {
COOP_PLANNER_INSTANCES(extern, double, PandaModel)
COOP_PLANNER_INSTANCES(extern, float, PandaModel)
}  // namespace coop

#endif
