// localOptim for the Panda in float (see coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_LOCAL_OPTIM_INSTANCES(, float, PandaModel)
namespace detail {
COOP_LOCAL_DETAIL_INSTANCES(, float, PandaModel)
}  // namespace detail
}  // namespace coop
