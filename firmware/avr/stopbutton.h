#pragma once
// The wired STOP button: a normally-closed push button from pin D19 (PD2, INT2) to GND,
// with the internal pull-up on. Closed (not pressed) pulls the pin low; pressing the
// button or cutting its wire lets the pull-up take it high, which stops the arm. Every
// edge of the pin holds the servos in its interrupt (servo.h) at once, bounce or not; only
// the release is debounced. D2, the usual Mega interrupt pin, already drives joint 0.

#include <stdint.h>

namespace board {

// Shared with the simavr harness (firmware/sim), which drives the pin.
constexpr uint8_t kStopButtonArduinoPin = 19;
constexpr char kStopButtonPort = 'D';
constexpr uint8_t kStopButtonBit = 2; //!< PD2 = INT2
//! The pin must stay low this long after its last edge to count as released [ms].
constexpr uint16_t kStopButtonReleaseMs = 50;

//! Pull-up on, any-edge interrupt on; a button already pressed (or no button wired)
//! holds the servos before the controller starts.
void stopButtonInit();

//! True while the pin is high, and until it has been low for kStopButtonReleaseMs.
bool stopButtonPressed();

} // namespace board
