#pragma once
// CRC-16/MCRF4XX: poly 0x1021 reflected (0x8408), init 0xFFFF, no final xor;
// "123456789" → 0x6F91. Same as avr-libc _crc_ccitt_update from 0xFFFF.

#include <stdint.h>

namespace proto {

const uint16_t kCrcInit = 0xFFFF;

//! Adds one byte to a running CRC.
uint16_t crc16Update(uint16_t crc, uint8_t byte);

//! CRC of `length` bytes, starting from `crc`.
uint16_t crc16(const uint8_t *data, uint16_t length, uint16_t crc = kCrcInit);

} // namespace proto
