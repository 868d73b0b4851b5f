#pragma once
// Umbrella header of the heap-free planner (firmware/).
#include "coop/planner/agreement.hpp"
#include "coop/planner/group_optim.hpp"
#include "coop/planner/joint_pd.hpp"
#include "coop/planner/local_optim.hpp"
#include "coop/planner/obstacles.hpp"
#include "coop/planner/paper_setup.hpp"
#include "coop/planner/params.hpp"
#include "coop/planner/reference_interpolator.hpp"
#include "coop/planner/results.hpp"
#include "coop/planner/robot_setup.hpp"
#include "coop/planner/validation.hpp"
#include "coop/planner/workspace.hpp"
