#pragma once
// The planner's result: one exact constant-jerk profile per joint, all of one duration.

#include "common/types.h"
#include "trajectory/jerkprofile.h"

#include <array>

namespace spoonbot {

class OtgTrajectory
{
public:
    OtgTrajectory() = default;
    OtgTrajectory(const std::array<JerkProfile, kJointCount> &joints, double durationS, int limitingJoint)
        : m_joints(joints), m_durationS(durationS), m_limitingJoint(limitingJoint) {}

    double durationS() const { return m_durationS; } //!< [s]
    //! 0-based joint whose own minimum or blocked interval set the duration.
    int limitingJoint() const { return m_limitingJoint; }
    const JerkProfile &joint(int i) const { return m_joints[static_cast<std::size_t>(i)]; }
    //! State of every joint at t [s] (clamped to [0, durationS()]), jerk included.
    JointState at(double tS) const;

private:
    std::array<JerkProfile, kJointCount> m_joints{};
    double m_durationS = 0.0;
    int m_limitingJoint = 0;
};

} // namespace spoonbot
