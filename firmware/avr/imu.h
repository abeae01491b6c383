#pragma once
// MPU6050 accelerometer on TWI (address 0x68, +-2 g range), sampled at a fixed rate from
// the main loop. A missing sensor is retried once a second and reported as missing.

#include <stdint.h>

namespace board {

//! Sampling period [ms].
constexpr uint16_t kImuPeriodMs = 20;
//! Retry period while the sensor does not answer [ms].
constexpr uint16_t kImuRetryMs = 1000;

void imuInit();

//! Call once per servo frame, right after the tick; talks to the sensor only when a
//! sample is due.
void imuPoll(uint32_t nowMs);

//! Latest sample [mg] in the sensor frame; false while the sensor is missing.
bool imuAccel(int16_t accelMg[3]);

} // namespace board
