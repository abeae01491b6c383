#pragma once
// Five servo outputs from the 16-bit timers in fast PWM mode 14 (TOP = ICRn = 39999,
// prescaler 8): 0.5 us ticks, 20 ms frames, jitter-free pulses generated in hardware.
// Timer3 drives joints 0-2 (pins 2, 3, 5), Timer1 joints 3-4 (pins 11, 12); see
// servopins.h. Timer1's overflow marks the start of each frame; its compare C (0.25 ms
// before the frame ends, when every output is low) applies the requested widths, so a
// servo only ever sees whole pulses and a width set during frame n is emitted from frame
// n+1. A hold (STOP, fault, STOP button) stops that: the widths last applied stay.

#include "servopins.h"

#include <stdint.h>

namespace board {

constexpr uint8_t kServoCount = sizeof kServoPins / sizeof kServoPins[0];
//! Length of one servo frame [0.5 us ticks] (20 ms).
constexpr uint16_t kServoFrameHalfMicros = 40000;
//! Widest pulse the board emits [0.5 us ticks] (3 ms); no hobby servo takes more, so a
//! larger request is a bug upstream and is clamped rather than passed to the servo.
constexpr uint16_t kServoMaxPulseHalfMicros = 6000;

//! How long before a frame starts the widths for it are applied [0.5 us ticks]
//! (0.25 ms): a hold latched earlier reaches that frame.
constexpr uint16_t kApplyLeadHalfMicros = 500;

//! Starts both timers in step, all outputs low (no pulse), frame interrupt on.
void servoInit();

//! Pulse width of `joint` from the next frame on [0.5 us ticks]; 0 = no pulse (the pin
//! is disconnected and held low).
void servoSetPulse(uint8_t joint, uint16_t halfMicros);

//! From now on every output keeps the width it is emitting; widths requested and not yet
//! applied are dropped. Safe in an interrupt (the STOP frame and STOP button ISRs call it).
void servoHold();
//! Ends the hold: requested widths are applied again from the next frame on.
void servoRelease();
bool servoHeld();
//! True when the widths requested last were applied before any hold (false: dropped).
bool servoLastApplied();

//! True (once) for every 20 ms frame that started since the previous call.
bool servoTakeFrame();

} // namespace board
