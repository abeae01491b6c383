#pragma once
// Millisecond clock from Timer0 (CTC, 1 kHz compare interrupt).

#include <stdint.h>

namespace board {

void clockInit();

//! Monotonic time since clockInit() [ms]; wraps after 49.7 days.
uint32_t clockMillis();

} // namespace board
