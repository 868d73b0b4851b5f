#pragma once
// Umbrella header of the heap-free kinematics library.
#include "coop/kinematics/forward_kinematics.hpp"
#include "coop/kinematics/jacobian.hpp"
#include "coop/kinematics/jacobian_derivative.hpp"
#include "coop/kinematics/panda_model.hpp"
#include "coop/kinematics/points_of_interest.hpp"
#include "coop/kinematics/pose_error.hpp"
#include "coop/kinematics/pose_mean.hpp"
#include "coop/kinematics/sincos.hpp"
#include "coop/kinematics/so3.hpp"
#include "coop/kinematics/status.hpp"
#include "coop/kinematics/transform.hpp"
#include "coop/kinematics/types.hpp"
