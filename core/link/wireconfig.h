#pragma once
// The CONFIG message of each joint, from the robot model's calibration and limits. No Qt.

#include "common/error.h"
#include "protocol/messages.h"
#include "robot/robotmodel.h"

namespace spoonbot {

//! Widest angle range CONFIG accepts (PROTOCOL.md) [deg].
inline constexpr double kWireAngleLimitDeg = 180.0;
//! Widest velocity limit CONFIG accepts [deg/s].
inline constexpr double kWireVelocityLimitDegS = 600.0;

//! The wire configuration of `joint` (0-based). The firmware's angle range is the model's
//! intersected with what CONFIG can carry (±180 deg): tighter on the robot is safe, and the
//! host still plans within the model. ConfigInvalid, naming the joint and the field, when
//! the result fails the firmware's own checks.
Result<proto::JointConfig> toJointConfig(const RobotModel &model, int joint);

} // namespace spoonbot
