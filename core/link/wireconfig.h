#pragma once
// The CONFIG message of each joint, from the robot model's calibration and limits. No Qt.

#include "common/error.h"
#include "protocol/messages.h"
#include "robot/robotmodel.h"

namespace spoonbot {

//! Widest velocity limit CONFIG accepts [deg/s].
inline constexpr double kWireVelocityLimitDegS = 600.0;

//! The wire configuration of `joint` (0-based): the model's calibration and limits, the
//! velocity limit capped at what CONFIG carries. ConfigInvalid, naming the joint and the
//! field, when the result fails the firmware's own checks (e.g. a range beyond ±320 deg).
Result<proto::JointConfig> toJointConfig(const RobotModel &model, int joint);

} // namespace spoonbot
