#include "robot/robotvalidation.h"

#include "common/numberformat.h"
#include "protocol/messages.h"

#include <cmath>
#include <string>
#include <tuple>
#include <utility>

namespace spoonbot {

namespace {

// Tolerance for "unit vector" and "perpendicular" [1]: JSON holds ~17 digits, hand-typed
// files hold fewer, so 1e-6 accepts 0.7071068 but rejects real mistakes.
constexpr double kUnitTolerance = 1e-6;
// A hobby servo joint cannot turn more than a full circle [deg].
constexpr double kMaxRangeDeg = 360.0;

Error invalid(const std::string &path, const std::string &what, int joint = -1)
{
    return Error{ErrorCode::ConfigInvalid, path + " " + what, joint};
}

std::string valueText(double value, const char *unit)
{
    std::string text = "is " + formatNumber(value);
    if (unit[0] != '\0')
        text += std::string(" ") + unit;
    return text;
}

VoidResult finite(const std::string &path, double value, const char *unit, int joint)
{
    if (std::isfinite(value))
        return Done{};
    return invalid(path, valueText(value, unit) + "; must be a finite number", joint);
}

VoidResult positive(const std::string &path, double value, const char *unit, int joint)
{
    if (std::isfinite(value) && value > 0.0)
        return Done{};
    return invalid(path, valueText(value, unit) + "; must be > 0", joint);
}

// What CONFIG can carry to the firmware, in the model's units.
constexpr double kCdegPerDeg = 100.0;
constexpr double kFirmwareAngleBoundDeg = proto::kConfigAngleBoundCdeg / kCdegPerDeg;
constexpr double kFirmwareVelocityFloorDegS = proto::kConfigVelocityFloorCdegS / kCdegPerDeg;
constexpr double kFirmwareVelocityCeilingDegS = proto::kConfigVelocityCeilingCdegS / kCdegPerDeg;

//! `value` within [low, high] `unit`, the range the firmware accepts: a model it would refuse,
//! or that the host would have to change on the way, is refused here.
VoidResult withinFirmware(const std::string &path, double value, double low, double high, const char *unit, int joint)
{
    if (value >= low && value <= high)
        return Done{};
    return invalid(path, valueText(value, unit) + "; the firmware accepts " + formatNumber(low) + " to "
                             + formatNumber(high) + " " + unit, joint);
}

VoidResult unitVector(const std::string &path, const Eigen::Vector3d &v)
{
    if (!v.allFinite())
        return invalid(path, "has a non-finite component; must be a unit vector");
    if (std::abs(v.norm() - 1.0) > kUnitTolerance)
        return invalid(path, "has length " + formatNumber(v.norm()) + "; must be a unit vector");
    return Done{};
}

VoidResult validateDh(const DhRow &dh, const std::string &path, int joint)
{
    for (const auto &[field, value, unit] : {std::tuple{"a_mm", dh.aMm, "mm"},
                                             std::tuple{"alpha_deg", dh.alphaDeg, "deg"},
                                             std::tuple{"d_mm", dh.dMm, "mm"},
                                             std::tuple{"theta_offset_deg", dh.thetaOffsetDeg, "deg"}}) {
        if (auto s = finite(path + "." + field, value, unit, joint); !s)
            return s;
    }
    return Done{};
}

VoidResult validateLimits(const JointLimits &l, const std::string &path, int joint)
{
    if (auto s = finite(path + ".min_deg", l.minDeg, "deg", joint); !s)
        return s;
    if (auto s = finite(path + ".max_deg", l.maxDeg, "deg", joint); !s)
        return s;
    if (l.minDeg >= l.maxDeg)
        return invalid(path + ".min_deg", valueText(l.minDeg, "deg") + "; must be < max_deg ("
                                              + formatNumber(l.maxDeg) + " deg)", joint);
    if (l.maxDeg - l.minDeg > kMaxRangeDeg)
        return invalid(path + ".max_deg", valueText(l.maxDeg, "deg") + "; the range from min_deg ("
                                              + formatNumber(l.minDeg) + " deg) must not exceed 360 deg",
                       joint);
    for (const auto &[field, value] : {std::pair{".min_deg", l.minDeg}, std::pair{".max_deg", l.maxDeg}}) {
        if (auto s = withinFirmware(path + field, value, -kFirmwareAngleBoundDeg, kFirmwareAngleBoundDeg, "deg", joint); !s)
            return s;
    }
    if (auto s = positive(path + ".max_velocity_deg_s", l.maxVelocityDegS, "deg/s", joint); !s)
        return s;
    if (auto s = withinFirmware(path + ".max_velocity_deg_s", l.maxVelocityDegS, kFirmwareVelocityFloorDegS,
                                kFirmwareVelocityCeilingDegS, "deg/s", joint);
        !s)
        return s;
    if (auto s = positive(path + ".max_accel_deg_s2", l.maxAccelDegS2, "deg/s^2", joint); !s)
        return s;
    return positive(path + ".max_jerk_deg_s3", l.maxJerkDegS3, "deg/s^3", joint);
}

VoidResult validateServo(const ServoCalibration &c, const JointLimits &l, const std::string &path, int joint)
{
    if (auto s = finite(path + ".zero_pulse_us", c.zeroPulseUs, "us", joint); !s)
        return s;
    if (auto s = positive(path + ".us_per_deg", c.usPerDeg, "us/deg", joint); !s)
        return s;
    if (c.direction != 1 && c.direction != -1)
        return invalid(path + ".direction", "is " + std::to_string(c.direction) + "; must be 1 or -1", joint);
    if (auto s = positive(path + ".min_pulse_us", c.minPulseUs, "us", joint); !s)
        return s;
    if (auto s = finite(path + ".max_pulse_us", c.maxPulseUs, "us", joint); !s)
        return s;
    if (auto s = withinFirmware(path + ".min_pulse_us", c.minPulseUs, proto::kConfigPulseFloorUs,
                                proto::kConfigPulseCeilingUs, "us", joint);
        !s)
        return s;
    if (auto s = withinFirmware(path + ".max_pulse_us", c.maxPulseUs, proto::kConfigPulseFloorUs,
                                proto::kConfigPulseCeilingUs, "us", joint);
        !s)
        return s;
    if (c.minPulseUs >= c.maxPulseUs)
        return invalid(path + ".min_pulse_us", valueText(c.minPulseUs, "us") + "; must be < max_pulse_us ("
                                                   + formatNumber(c.maxPulseUs) + " us)", joint);
    // Every angle the limits allow must map to a pulse the servo accepts.
    for (const auto &[field, angleDeg] : {std::pair{"min_deg", l.minDeg}, std::pair{"max_deg", l.maxDeg}}) {
        const double pulseUs = c.zeroPulseUs + c.direction * c.usPerDeg * angleDeg;
        if (pulseUs < c.minPulseUs || pulseUs > c.maxPulseUs)
            return invalid(path, "maps limits." + std::string(field) + " (" + formatNumber(angleDeg)
                                     + " deg) to " + formatNumber(pulseUs) + " us; must be within ["
                                     + formatNumber(c.minPulseUs) + ", " + formatNumber(c.maxPulseUs) + "] us",
                           joint);
    }
    return Done{};
}

VoidResult validateTool(const ToolFrame &tool)
{
    if (!tool.tipMm.allFinite())
        return invalid("tool.tip_mm", "has a non-finite component [mm]; must be finite");
    if (auto s = unitVector("tool.up_normal", tool.upNormal); !s)
        return s;
    if (auto s = unitVector("tool.forward", tool.forward); !s)
        return s;
    const double dot = tool.upNormal.dot(tool.forward);
    if (std::abs(dot) > kUnitTolerance)
        return invalid("tool.forward", "is not perpendicular to tool.up_normal (dot product "
                                           + formatNumber(dot) + "); must be perpendicular");
    return Done{};
}

} // namespace

VoidResult validateRobotModel(const RobotModel &model)
{
    if (model.name.empty())
        return invalid("name", "is empty; must name the robot");
    for (int i = 0; i < kJointCount; ++i) {
        const std::string path = "joints[" + std::to_string(i) + "]";
        const auto at = static_cast<std::size_t>(i);
        if (auto s = validateDh(model.dh[at], path + ".dh", i); !s)
            return s;
        if (auto s = validateLimits(model.limits[at], path + ".limits", i); !s)
            return s;
        if (auto s = validateServo(model.calibration[at], model.limits[at], path + ".servo", i); !s)
            return s;
        const double homeDeg = model.homeDeg[i];
        const JointLimits &l = model.limits[at];
        if (!(homeDeg >= l.minDeg && homeDeg <= l.maxDeg))
            return invalid(path + ".home_deg", valueText(homeDeg, "deg") + "; must be within ["
                                                   + formatNumber(l.minDeg) + ", " + formatNumber(l.maxDeg) + "] deg",
                           i);
    }
    return validateTool(model.tool);
}

} // namespace spoonbot
