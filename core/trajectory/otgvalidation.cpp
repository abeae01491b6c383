#include "trajectory/otgvalidation.h"

#include "common/numberformat.h"

#include <cmath>
#include <string>

namespace spoonbot {

namespace {

std::string num(double x) { return formatNumber(x, 6); }

Error fail(ErrorCode code, int joint, const std::string &message)
{
    return Error{code, "joint " + std::to_string(joint + 1) + ": " + message, joint};
}

VoidResult checkJoint(const OtgJointInput &in, int j)
{
    const struct
    {
        const char *name;
        double value;
        const char *unit;
    } finite[] = {
        {"max velocity", in.limits.maxVelocityDegS, "deg/s"},
        {"max acceleration", in.limits.maxAccelDegS2, "deg/s^2"},
        {"max jerk", in.limits.maxJerkDegS3, "deg/s^3"},
        {"start position", in.start.positionDeg, "deg"},
        {"start velocity", in.start.velocityDegS, "deg/s"},
        {"start acceleration", in.start.accelDegS2, "deg/s^2"},
        {"goal position", in.goalDeg, "deg"},
        {"goal velocity", in.goalVelocityDegS, "deg/s"},
    };
    for (const auto &f : finite) {
        if (!std::isfinite(f.value))
            return fail(ErrorCode::InvalidArgument, j, std::string(f.name) + " is " + num(f.value) + " " + f.unit + "; must be finite");
    }
    for (int i = 0; i < 3; ++i) {
        if (!(finite[i].value > 0.0))
            return fail(ErrorCode::InvalidArgument, j, std::string(finite[i].name) + " is " + num(finite[i].value) + " " + finite[i].unit + "; must be > 0");
    }
    const double vMax = in.limits.maxVelocityDegS;
    const double aMax = in.limits.maxAccelDegS2;
    const double v0 = in.start.velocityDegS;
    const double a0 = in.start.accelDegS2;
    if (std::abs(v0) > vMax)
        return fail(ErrorCode::JointLimit, j, "start velocity " + num(v0) + " deg/s exceeds the velocity limit " + num(vMax) + " deg/s");
    if (std::abs(a0) > aMax)
        return fail(ErrorCode::JointLimit, j, "start acceleration " + num(a0) + " deg/s^2 exceeds the acceleration limit " + num(aMax) + " deg/s^2");
    if (std::abs(in.goalVelocityDegS) > vMax)
        return fail(ErrorCode::JointLimit, j, "goal velocity " + num(in.goalVelocityDegS) + " deg/s exceeds the velocity limit " + num(vMax) + " deg/s");
    // Ramping a0 to 0 at full jerk changes the velocity by a0 |a0| / (2 jMax): no motion does less.
    const double vAfterBrake = v0 + a0 * std::abs(a0) / (2.0 * in.limits.maxJerkDegS3);
    if (std::abs(vAfterBrake) > vMax * (1.0 + 1e-12))
        return fail(ErrorCode::Infeasible, j, "start acceleration " + num(a0) + " deg/s^2 at velocity " + num(v0)
                    + " deg/s must overshoot the velocity limit " + num(vMax) + " deg/s (reaches " + num(vAfterBrake)
                    + " deg/s when braked at full jerk)");
    return Done{};
}

} // namespace

VoidResult validateOtgInput(const OtgInput &input)
{
    for (int j = 0; j < kJointCount; ++j) {
        const VoidResult r = checkJoint(input.joints[static_cast<std::size_t>(j)], j);
        if (!r)
            return r;
    }
    return Done{};
}

} // namespace spoonbot
