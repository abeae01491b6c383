#include "trajectory/otgtrajectory.h"

#include <algorithm>

namespace spoonbot {

JointState OtgTrajectory::at(double tS) const
{
    const double t = std::clamp(tS, 0.0, m_durationS);
    JointState out;
    for (int i = 0; i < kJointCount; ++i) {
        const JerkProfile &p = m_joints[static_cast<std::size_t>(i)];
        const JerkState s = p.at(t);
        out.q[i] = s.positionDeg;
        out.v[i] = s.velocityDegS;
        out.a[i] = s.accelDegS2;
        out.j[i] = p.jerkAt(t);
    }
    return out;
}

} // namespace spoonbot
