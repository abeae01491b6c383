#pragma once
// One place that checks every field of a robot model before anything uses it. Plain C++.

#include "common/error.h"
#include "robot/robotmodel.h"

namespace spoonbot {

//! Checks every field; the first bad one is reported as ConfigInvalid with its JSON field
//! path, value and unit, e.g. "joints[2].limits.max_velocity_deg_s is -3 deg/s; must be > 0".
VoidResult validateRobotModel(const RobotModel &model);

} // namespace spoonbot
