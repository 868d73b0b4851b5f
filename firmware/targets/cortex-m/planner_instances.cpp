// The planner image's localOptim and groupOptim (planner_instances.hpp),
// compiled with the planner's own flags (COOP_PLANNER_OPT).
#undef COOP_IMAGE_SPLIT_PLANNER  // the definitions, not the extern declarations
#include "planner_instances.hpp"

#include "coop/kinematics/iiwa14_model.hpp"
#include "coop/kinematics/panda_model.hpp"

namespace coop {
COOP_PLANNER_INSTANCES(, COOP_TARGET_SCALAR, COOP_TARGET_MODEL)
}  // namespace coop
