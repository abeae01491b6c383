#include "imu.h"

#include "twi.h"

namespace board {
namespace {

constexpr uint8_t kAddress = 0x68;     // AD0 low
constexpr uint8_t kRegPwrMgmt1 = 0x6B; // 0 = wake, internal 8 MHz clock
constexpr uint8_t kRegAccelXoutH = 0x3B;
constexpr int32_t kLsbPerG = 16384;    // +-2 g full scale, the power-up default

bool s_present = false;
uint32_t s_nextMs = 0;
int16_t s_accelMg[3] = {0, 0, 0};

int16_t toMilliG(uint8_t high, uint8_t low)
{
    const int16_t raw = static_cast<int16_t>(static_cast<uint16_t>(high) << 8 | low);
    return static_cast<int16_t>(static_cast<int32_t>(raw) * 1000 / kLsbPerG);
}

bool sample()
{
    uint8_t bytes[6];
    if (!twiReadRegisters(kAddress, kRegAccelXoutH, bytes, sizeof bytes))
        return false;
    for (uint8_t axis = 0; axis < 3; ++axis)
        s_accelMg[axis] = toMilliG(bytes[2 * axis], bytes[2 * axis + 1]);
    return true;
}

} // namespace

void imuInit()
{
    twiInit();
}

void imuPoll(uint32_t nowMs)
{
    if (static_cast<int32_t>(nowMs - s_nextMs) < 0)
        return;
    if (!s_present)
        s_present = twiWriteRegister(kAddress, kRegPwrMgmt1, 0) && sample();
    else
        s_present = sample();
    s_nextMs = nowMs + (s_present ? kImuPeriodMs : kImuRetryMs);
}

bool imuAccel(int16_t accelMg[3])
{
    if (!s_present)
        return false;
    for (uint8_t axis = 0; axis < 3; ++axis)
        accelMg[axis] = s_accelMg[axis];
    return true;
}

} // namespace board
