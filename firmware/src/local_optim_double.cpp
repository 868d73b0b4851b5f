// localOptim for the Panda in double, and the LocalOptim internals the tests call (see
// coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_LOCAL_OPTIM_INSTANCES(, double, PandaModel)
namespace detail {
COOP_LOCAL_DETAIL_INSTANCES(, double, PandaModel)
}  // namespace detail
}  // namespace coop
