// groupOptim for the iiwa 14 in double (see coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_GROUP_OPTIM_INSTANCES(, double, Iiwa14Model)
}  // namespace coop
