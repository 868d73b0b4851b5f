// The planner's explicit instantiations in float (see coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_AGREEMENT_INSTANCES(, float)
COOP_PLANNER_INSTANCES(, float, PandaModel)
}  // namespace coop
