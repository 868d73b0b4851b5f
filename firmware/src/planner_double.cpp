// The planner's explicit instantiations in double (see coop/planner/instances.hpp).
#include "coop/planner/instances.hpp"

namespace coop {
COOP_AGREEMENT_INSTANCES(, double)
COOP_PLANNER_INSTANCES(, double, PandaModel)
namespace detail {
COOP_PLANNER_DETAIL_INSTANCES(, double, PandaModel)
}  // namespace detail
}  // namespace coop
