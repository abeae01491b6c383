#pragma once
// Everything one single-segment plan needs, as plain public fields (Ruckig style).

#include "common/types.h"
#include "robot/robotmodel.h"
#include "trajectory/boundaryconditions.h"
#include "trajectory/profilespec.h"

#include <array>
#include <optional>

namespace spoonbot {

struct TrajectoryInput
{
    JointVector startDeg = JointVector::Zero(); //!< [deg] position at t = 0
    JointVector goalDeg = JointVector::Zero();  //!< [deg] position at t = duration
    ProfileSpec profile;                        //!< shape shared by all joints
    BoundaryConditions boundary;                //!< rates at both ends (rest by default)
    //! [s] > 0; empty = the shortest duration that keeps every joint within the rate limits
    //! the profile can honour (boundedRateCount), the slowest joint setting it.
    std::optional<double> durationS;
    //! Position and rate limits of every joint; all rate limits must be > 0.
    std::array<JointLimits, kJointCount> limits{};
};

} // namespace spoonbot
