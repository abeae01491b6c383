#include "logic/safety.h"

namespace fw {

int16_t safety_clampAngle(const proto::JointConfig &config, int16_t angleCdeg, bool &clamped)
{
    if (angleCdeg < config.minAngleCdeg) {
        clamped = true;
        return config.minAngleCdeg;
    }
    if (angleCdeg > config.maxAngleCdeg) {
        clamped = true;
        return config.maxAngleCdeg;
    }
    return angleCdeg;
}

int16_t safety_maxStepCdeg(const proto::JointConfig &config)
{
    const uint32_t step = static_cast<uint32_t>(config.maxVelocityCdegS) * proto::kServoPeriodMs / 1000u;
    return static_cast<int16_t>(step);
}

int16_t safety_step(const proto::JointConfig &config, int16_t currentCdeg, int16_t targetCdeg,
                    bool &limited)
{
    const int32_t maxStep = safety_maxStepCdeg(config);
    const int32_t delta = static_cast<int32_t>(targetCdeg) - currentCdeg;
    if (delta > maxStep) {
        limited = true;
        return static_cast<int16_t>(currentCdeg + maxStep);
    }
    if (delta < -maxStep) {
        limited = true;
        return static_cast<int16_t>(currentCdeg - maxStep);
    }
    return targetCdeg;
}

} // namespace fw
