#pragma once
// A single-segment move within the model's limits, ready for RobotLink::execute().

#include "link/executableplan.h"
#include "robot/robotmodel.h"
#include "trajectory/planner.h"

namespace spoonbot::test {

inline ExecutablePlan plannedMove(const RobotModel &model, const JointVector &from, const JointVector &to,
                                        double durationS, const char *profile = "quintic")
{
    TrajectoryInput input;
    input.startDeg = from;
    input.goalDeg = to;
    input.profile = *parseProfile(profile);
    input.durationS = durationS;
    input.limits = model.limits;
    return toExecutablePlan(*planTrajectory(input), "move");
}

} // namespace spoonbot::test
