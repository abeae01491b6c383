#pragma once
// The watchdog resets the board when the main loop stalls (a hung TWI bus, a bug).

#include <stdint.h>

namespace board {

//! Time without watchdogKick() after which the board resets [ms] (nominal).
constexpr uint16_t kWatchdogTimeoutMs = 250;

//! Arms the watchdog; call once init is done.
void watchdogEnable();

//! Call once per main-loop pass and inside any long blocking work.
void watchdogKick();

} // namespace board
