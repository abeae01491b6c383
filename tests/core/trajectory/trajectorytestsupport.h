#pragma once
// Inputs shared by the trajectory suites: the paper's move (Tables IV-VII) and wide limits.

#include "trajectory/trajectoryinput.h"

namespace spoonbot::test {

//! Limits loose enough for any move of the paper: +-180 deg, rates 1e6.
inline std::array<JointLimits, kJointCount> wideLimits()
{
    std::array<JointLimits, kJointCount> limits{};
    for (JointLimits &l : limits)
        l = JointLimits{-180.0, 180.0, 1e6, 1e6, 1e6};
    return limits;
}

//! Tables IV/VI: initial and final angles of the five joints, tf = 6 s.
inline TrajectoryInput paperInput(const ProfileSpec &profile)
{
    TrajectoryInput in;
    in.startDeg << -12.5, 120.0, 0.5, 0.5, -101.0;
    in.goalDeg << 0.5, 76.0, -69.0, -6.0, 0.5;
    in.profile = profile;
    in.durationS = 6.0;
    in.limits = wideLimits();
    return in;
}

inline constexpr int kPaperJoint = 4;         //!< joint 5 reproduces Table VII
inline constexpr double kPaperDeltaDeg = 101.5; //!< [deg] joint 5: -101 -> 0.5
inline constexpr double kPaperDurationS = 6.0;  //!< [s]

} // namespace spoonbot::test
