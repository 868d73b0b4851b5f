#pragma once
// The planner's two entry points for the image's scalar and model
// (COOP_TARGET_SCALAR, COOP_TARGET_MODEL), compiled in their own translation
// unit (planner_instances.cpp) when COOP_IMAGE_SPLIT_PLANNER is defined, so
// that the planner can have optimisation flags of its own (COOP_PLANNER_OPT,
// e.g. -Os: flash) while the rest of the image keeps -O2 (Eigen's 4x4
// eigensolver of the agreement allocates at -Os).

#include "coop/planner/instances.hpp"  // COOP_PLANNER_INSTANCES

#if defined(COOP_IMAGE_SPLIT_PLANNER)
namespace coop {
COOP_PLANNER_INSTANCES(extern, COOP_TARGET_SCALAR, COOP_TARGET_MODEL)
}  // namespace coop
#endif
