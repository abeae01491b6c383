#pragma once
// The link's last check before a plan reaches the robot: every sampled setpoint within the
// joint's position range, every step within its velocity limit, nothing NaN, everything
// representable on the wire. No Qt.

#include "common/error.h"
#include "common/types.h"
#include "robot/robotmodel.h"

#include <array>
#include <vector>

namespace spoonbot {

//! Slack for rounding in the planner and the fixed-point wire format [deg].
inline constexpr double kPlanPositionToleranceDeg = 0.005;
//! Relative slack on the velocity limit (a plan at exactly the limit passes).
inline constexpr double kPlanVelocityTolerance = 1e-6;

//! Ok, or the first violation, naming the setpoint time, the joint (1-based), the value,
//! the limit and the unit. `periodS` is the servo period the positions were sampled at.
Status checkPlanLimits(const std::vector<JointVector> &positionsDeg, double periodS,
                       const std::array<JointLimits, kJointCount> &limits);

} // namespace spoonbot
