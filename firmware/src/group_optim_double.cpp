// groupOptim for the Panda in double, and the GroupOptim internals the tests call (see
// coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_GROUP_OPTIM_INSTANCES(, double, PandaModel)
namespace detail {
COOP_GROUP_DETAIL_INSTANCES(, double, PandaModel)
}  // namespace detail
}  // namespace coop
