#include "link/planvalidation.h"

#include "link/fixedpoint.h"

#include <cmath>
#include <sstream>

namespace spoonbot {

namespace {

Error violation(ErrorCode code, int joint, double tS, const std::string &what)
{
    std::ostringstream text;
    text << "joint " << joint + 1 << " at t = " << tS << " s: " << what;
    return Error{code, text.str(), joint};
}

} // namespace

Status checkPlanLimits(const std::vector<JointVector> &positionsDeg, double periodS,
                       const std::array<JointLimits, kJointCount> &limits)
{
    if (positionsDeg.empty())
        return Error{ErrorCode::InvalidArgument, "the plan has no setpoints", -1};
    for (std::size_t k = 0; k < positionsDeg.size(); ++k) {
        const double tS = static_cast<double>(k) * periodS;
        for (int j = 0; j < kJointCount; ++j) {
            const double q = positionsDeg[k][j];
            const JointLimits &limit = limits[static_cast<std::size_t>(j)];
            std::ostringstream value;
            if (!std::isfinite(q))
                return violation(ErrorCode::InvalidArgument, j, tS, "the position is not a number");
            if (q < limit.minDeg - kPlanPositionToleranceDeg || q > limit.maxDeg + kPlanPositionToleranceDeg
                || !fitsCdeg(q)) {
                value << "position " << q << " deg is outside " << limit.minDeg << ".." << limit.maxDeg
                      << " deg";
                return violation(ErrorCode::JointLimit, j, tS, value.str());
            }
            if (k == 0)
                continue;
            const double vDegS = std::abs(q - positionsDeg[k - 1][j]) / periodS;
            if (vDegS > limit.maxVelocityDegS * (1.0 + kPlanVelocityTolerance)) {
                value << "velocity " << vDegS << " deg/s exceeds the limit " << limit.maxVelocityDegS
                      << " deg/s";
                return violation(ErrorCode::JointLimit, j, tS, value.str());
            }
        }
    }
    return Done{};
}

} // namespace spoonbot
