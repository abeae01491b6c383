#include "logic/servo.h"

namespace fw {

uint16_t servo_pulseHalfUs(const proto::JointConfig &config, int16_t angleCdeg)
{
    // [0.01 us/deg] · [0.01 deg] = [1e-4 us]; one 0.5 us tick is 5000 of those.
    // |65535 · 32768| < 2^31, so int32 cannot overflow.
    const int32_t product = static_cast<int32_t>(config.usPerDegX100) * angleCdeg;
    const int32_t offsetTicks = (product >= 0 ? product + 2500 : product - 2500) / 5000;
    const int32_t pulse = 2 * static_cast<int32_t>(config.zeroPulseUs) + config.direction * offsetTicks;
    const int32_t low = 2 * static_cast<int32_t>(config.minPulseUs);
    const int32_t high = 2 * static_cast<int32_t>(config.maxPulseUs);
    return static_cast<uint16_t>(pulse < low ? low : (pulse > high ? high : pulse));
}

} // namespace fw
