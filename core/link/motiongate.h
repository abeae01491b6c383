#pragma once
// The one gate every motion passes before a byte of it is sent. It samples the plan at the
// servo period and checks the stream the servos will really play: the arm at rest where it
// holds before it, the setpoints, and the arm at rest at the last one after it. No Qt.

#include "common/error.h"
#include "common/types.h"
#include "link/executableplan.h"
#include "robot/robotmodel.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace spoonbot {

//! Slack for rounding in the planner and the fixed-point wire format [deg].
inline constexpr double kPlanPositionToleranceDeg = 0.005;
//! Relative slack on the velocity, acceleration and jerk limits (a plan at a limit passes).
inline constexpr double kPlanRateTolerance = 1e-6;

//! What the gate checks a plan against.
struct MotionGate
{
    double periodS = 0.02;                             //!< [s] servo period of the firmware
    std::array<JointLimits, kJointCount> limits{};     //!< the robot model's, never a plan's own
    //! [deg] where the powered arm holds; empty while the servos are off (no pose to start from).
    std::optional<JointVector> holdingDeg;
    double startToleranceDeg = 0.5;                    //!< [deg] farthest start from holdingDeg
    std::size_t maxSetpoints = 32767;                  //!< one stream's capacity
};

//! The setpoints to stream [deg], one per servo tick, or the first reason the plan may not
//! run: its duration (finite, at least one servo period), the setpoint count, where it starts
//! (within startToleranceDeg of holdingDeg), any position outside its joint's range or not
//! representable on the wire, and any velocity, acceleration or jerk, by finite differences
//! over the played stream, above its limit — the first step from the holding pose and the
//! stop after the last setpoint included (so a plan that ends moving is refused). The reason
//! names the joint (1-based), the time, the value, the limit and the unit.
Result<std::vector<JointVector>> passGate(const ExecutablePlan &plan, const MotionGate &gate);

} // namespace spoonbot
