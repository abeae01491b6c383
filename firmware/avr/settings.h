#pragma once
// Settings storage in the ATmega2560's 4 KiB EEPROM.

#include <stdint.h>

namespace board {

//! EEPROM size [bytes].
constexpr uint16_t kSettingsBytes = 4096;

//! Reads `length` bytes from `address`; bytes beyond the EEPROM read as 0xFF (erased).
void settingsRead(uint16_t address, uint8_t *data, uint16_t length);

//! Writes only the bytes that differ (3.4 ms each) and kicks the watchdog between them;
//! bytes beyond the EEPROM are ignored.
void settingsWrite(uint16_t address, const uint8_t *data, uint16_t length);

} // namespace board
