#pragma once
// Input of the time-optimal jerk-limited planner (OTG: online trajectory generation), as
// plain public fields: per joint its limits, its start state and its goal.

#include "common/types.h"
#include "trajectory/extremalpath.h"

#include <array>

namespace spoonbot {

struct OtgJointInput
{
    JerkLimits limits;         //!< symmetric: |v| <= vMax, |a| <= aMax, |j| <= jMax
    JerkState start;           //!< any state within the limits
    double goalDeg = 0.0;      //!< [deg]
    double goalVelocityDegS = 0.0; //!< [deg/s], |vf| <= vMax; the goal acceleration is 0
};

struct OtgInput
{
    std::array<OtgJointInput, kJointCount> joints{};
};

} // namespace spoonbot
