#pragma once
// Blocking TWI (I2C) master transfers in which every wait has a timeout, so a missing or
// stuck device costs at most a few milliseconds and never hangs the firmware.

#include <stdint.h>

namespace board {

//! Bus clock [Hz].
constexpr uint32_t kTwiClockHz = 400000;

void twiInit();

//! Writes one register of the 7-bit device `address`; false on NACK or timeout.
bool twiWriteRegister(uint8_t address, uint8_t reg, uint8_t value);

//! Reads `length` consecutive registers from `reg` on; false on NACK or timeout.
bool twiReadRegisters(uint8_t address, uint8_t reg, uint8_t *data, uint8_t length);

} // namespace board
