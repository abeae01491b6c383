#pragma once
// Checks shared by the OTG suites: limits from the exact peaks and by dense sampling, the
// end state, and every joint's profile lasting the planned duration.

#include "trajectory/otginput.h"
#include "trajectory/otgtrajectory.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace spoonbot::test {

struct OtgCheck
{
    double limitExcess = 0.0; //!< worst |rate| / limit - 1 over peaks and samples (<= 0: held)
    double endError = 0.0;    //!< worst end error: position [deg] / max(1, |goal|), rates / limit
    double durationError = 0.0; //!< worst |joint duration - planned| / planned
    std::string worst;        //!< which joint and quantity set limitExcess
};

inline OtgCheck checkOtg(const OtgTrajectory &traj, const OtgInput &in, int samples)
{
    OtgCheck c;
    c.limitExcess = -1.0;
    const double T = traj.durationS();
    const auto note = [&](int joint, const char *what, double value, double limit) {
        const double excess = std::abs(value) / limit - 1.0;
        if (excess > c.limitExcess) {
            c.limitExcess = excess;
            c.worst = "joint " + std::to_string(joint + 1) + " " + what;
        }
    };
    for (int j = 0; j < kJointCount; ++j) {
        const OtgJointInput &ji = in.joints[static_cast<std::size_t>(j)];
        const JerkProfile &p = traj.joint(j);
        const JerkPeaks peak = p.peaks();
        note(j, "peak velocity", peak.velocityDegS, ji.limits.maxVelocityDegS);
        note(j, "peak acceleration", peak.accelDegS2, ji.limits.maxAccelDegS2);
        note(j, "peak jerk", peak.jerkDegS3, ji.limits.maxJerkDegS3);
        for (int i = 0; i <= samples; ++i) {
            const double t = T * i / samples;
            const JerkState s = p.at(t);
            note(j, "sampled velocity", s.velocityDegS, ji.limits.maxVelocityDegS);
            note(j, "sampled acceleration", s.accelDegS2, ji.limits.maxAccelDegS2);
            note(j, "sampled jerk", p.jerkAt(t), ji.limits.maxJerkDegS3);
        }
        const JerkState e = p.end();
        c.endError = std::max({c.endError, std::abs(e.positionDeg - ji.goalDeg) / std::max(1.0, std::abs(ji.goalDeg)),
                               std::abs(e.velocityDegS - ji.goalVelocityDegS) / ji.limits.maxVelocityDegS,
                               std::abs(e.accelDegS2) / ji.limits.maxAccelDegS2});
        if (T > 0.0)
            c.durationError = std::max(c.durationError, std::abs(p.durationS() - T) / T);
    }
    return c;
}

} // namespace spoonbot::test
