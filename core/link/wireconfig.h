#pragma once
// The CONFIG message of each joint, from the robot model's calibration and limits. No Qt.

#include "common/error.h"
#include "protocol/messages.h"
#include "robot/robotmodel.h"

namespace spoonbot {

//! The wire configuration of `joint` (0-based): the model's calibration and limits, as they
//! are (robot validation already refuses what CONFIG cannot carry). ConfigInvalid, naming the
//! joint and the field, when the result fails the firmware's own checks.
Result<proto::JointConfig> toJointConfig(const RobotModel &model, int joint);

} // namespace spoonbot
