#pragma once
// The options that describe one synchronized move: --from, --to, --duration or the
// limits, and the boundary conditions of polynomial profiles.

#include "common/error.h"
#include "robot/robotmodel.h"
#include "trajectory/trajectory.h"
#include "trajectory/trajectoryinput.h"

#include <QCommandLineParser>

namespace spoonbot::cli {

void addMoveOptions(QCommandLineParser &parser);

//! The move for `profile`: numbers are checked here, the move itself by planTrajectory.
//! Without --duration the limits are the robot's, overridden by --vmax/--amax/--jmax.
Result<TrajectoryInput> moveFromOptions(const QCommandLineParser &parser, const RobotModel &model,
                                        const ProfileSpec &profile);

//! The move of --robot and the move options with the named profile, planned.
Result<Trajectory> planFromOptions(const QCommandLineParser &parser, const QString &profileName);

} // namespace spoonbot::cli
