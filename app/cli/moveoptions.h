#pragma once
// The options that describe one synchronized move: --from, --to, --duration or the
// limits, and the boundary conditions of polynomial profiles.

#include "options.h"

#include "common/error.h"
#include "robot/robotmodel.h"
#include "trajectory/trajectory.h"
#include "trajectory/trajectoryinput.h"

#include <QCommandLineParser>

namespace spoonbot::cli {

void addMoveOptions(QCommandLineParser &parser);

//! The move for `profile`: numbers are checked here, the move itself by planTrajectory.
//! Without --duration the limits are the robot's, overridden by --vmax/--amax/--jmax.
//! --from and --to are checked as `check` says (NoLimits also widens the planner's ranges).
Result<TrajectoryInput> moveFromOptions(const QCommandLineParser &parser, const RobotModel &model,
                                        const ProfileSpec &profile, JointCheck check);

//! The move of --robot and the move options with the named profile, planned; a move longer
//! than kMaxDurationS is refused.
Result<Trajectory> planFromOptions(const QCommandLineParser &parser, const QString &profileName, JointCheck check);

} // namespace spoonbot::cli
