#include "link/wireconfig.h"

#include "link/fixedpoint.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace spoonbot {

namespace {

std::uint16_t roundU16(double value)
{
    return static_cast<std::uint16_t>(std::clamp(std::lround(value), 0L, 65535L));
}

} // namespace

Result<proto::JointConfig> toJointConfig(const RobotModel &model, int joint)
{
    const auto index = static_cast<std::size_t>(joint);
    const ServoCalibration &servo = model.calibration[index];
    const JointLimits &limits = model.limits[index];
    proto::JointConfig config;
    config.zeroPulseUs = roundU16(servo.zeroPulseUs);
    config.usPerDegX100 = roundU16(servo.usPerDeg * 100.0);
    config.direction = static_cast<std::int8_t>(servo.direction);
    config.minPulseUs = roundU16(servo.minPulseUs);
    config.maxPulseUs = roundU16(servo.maxPulseUs);
    config.minAngleCdeg = toCdeg(limits.minDeg);
    config.maxAngleCdeg = toCdeg(limits.maxDeg);
    config.maxVelocityCdegS = roundU16(limits.maxVelocityDegS * kCdegPerDeg);

    const proto::Code check = proto::checkJointConfig(config);
    if (check == proto::Code::Ok)
        return config;
    return Error{ErrorCode::ConfigInvalid,
                 "joint " + std::to_string(joint + 1) + ": the firmware would reject its calibration ("
                     + proto::codeName(check) + "): pulses " + std::to_string(config.minPulseUs) + ".."
                     + std::to_string(config.maxPulseUs) + " us, zero " + std::to_string(config.zeroPulseUs)
                     + " us, " + std::to_string(servo.usPerDeg) + " us/deg, angles "
                     + std::to_string(limits.minDeg) + ".." + std::to_string(limits.maxDeg) + " deg, "
                     + std::to_string(limits.maxVelocityDegS) + " deg/s",
                 joint};
}

} // namespace spoonbot
