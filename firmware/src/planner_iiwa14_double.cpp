// The planner's explicit instantiations for the KUKA iiwa 14 in double (see
// coop/planner/instances.hpp): the host tools' and the Linux node's second
// model. Its float instance lives only in the bare-metal image built for it.
#include "coop/planner/instances.hpp"

namespace coop {
COOP_PLANNER_INSTANCES(, double, Iiwa14Model)
}  // namespace coop
