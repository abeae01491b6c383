#pragma once
// One telemetry sample recorded while a plan ran on the robot, in plan time.

#include "common/types.h"

#include <array>
#include <optional>

namespace spoonbot {

struct MeasuredSample
{
    double tS = 0.0;                                //!< [s] from the start of the executed plan
    JointVector setpointDeg = JointVector::Zero();  //!< [deg] what the firmware commanded
    std::optional<JointVector> actualDeg;           //!< [deg] measured joint angles, if the arm reports them
    std::array<double, 3> accelMS2{};               //!< [m/s^2] IMU specific force, sensor frame (zero without IMU)
};

} // namespace spoonbot
