#pragma once
// Servo mapping module: joint angle → servo pulse through the joint's calibration.

#include "protocol/messages.h"

#include <stdint.h>

namespace fw {

//! Pulse width for `angleCdeg` [0.01 deg]: zeroPulse + direction · usPerDeg · angle,
//! rounded to the nearest 0.5 us tick and clamped to [minPulse, maxPulse]
//! [0.5 us ticks].
uint16_t servo_pulseHalfUs(const proto::JointConfig &config, int16_t angleCdeg);

} // namespace fw
