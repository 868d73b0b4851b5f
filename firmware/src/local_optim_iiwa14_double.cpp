// localOptim for the iiwa 14 in double (see coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_LOCAL_OPTIM_INSTANCES(, double, Iiwa14Model)
namespace detail {
COOP_LOCAL_DETAIL_INSTANCES(, double, Iiwa14Model)
}  // namespace detail
}  // namespace coop
