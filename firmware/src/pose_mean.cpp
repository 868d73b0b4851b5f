// The agreement's pose means in double and float (see coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_AGREEMENT_INSTANCES(, double)
COOP_AGREEMENT_INSTANCES(, float)
}  // namespace coop
