#pragma once
// --robot FILE: use a robot file instead of the built-in arm.

#include "common/error.h"
#include "robot/robotmodel.h"

#include <QCommandLineParser>

namespace spoonbot::cli {

void addRobotOption(QCommandLineParser &parser);
//! The built-in arm, or the --robot file (validated).
Result<RobotModel> robotFromOptions(const QCommandLineParser &parser);

} // namespace spoonbot::cli
