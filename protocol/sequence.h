#pragma once
// Setpoint sequence numbers (u16, wrapping): detects replayed and skipped batches.

#include "protocol/protocol.h"

#include <stdint.h>

namespace proto {

//! Ok when `first == expected`; SeqReplay when `first` is behind `expected` (modular, by
//! at most half the range: exactly half counts as behind); SeqGap when it is ahead.
Code checkSequence(uint16_t expected, uint16_t first);

} // namespace proto
