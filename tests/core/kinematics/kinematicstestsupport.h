#pragma once
// Joint vectors for the kinematics tests: typed by hand, or drawn within the joint limits.

#include "common/types.h"
#include "robot/robotmodel.h"

#include <random>

namespace spoonbot::test {

inline JointVector joints(double a, double b, double c, double d, double e)
{
    JointVector q;
    q << a, b, c, d, e;
    return q;
}

inline JointVector randomWithinLimits(const RobotModel &m, std::mt19937 &rng)
{
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = m.limits[static_cast<std::size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(l.minDeg, l.maxDeg)(rng);
    }
    return q;
}

} // namespace spoonbot::test
