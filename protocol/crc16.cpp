#include "protocol/crc16.h"

namespace proto {

uint16_t crc16Update(uint16_t crc, uint8_t byte)
{
    // Reflected CRC: shift right, fold the reflected polynomial in on a carried-out 1.
    crc = static_cast<uint16_t>(crc ^ byte);
    for (uint8_t bit = 0; bit < 8; ++bit)
        crc = (crc & 1u) ? static_cast<uint16_t>((crc >> 1) ^ 0x8408u) : static_cast<uint16_t>(crc >> 1);
    return crc;
}

uint16_t crc16(const uint8_t *data, uint16_t length, uint16_t crc)
{
    for (uint16_t i = 0; i < length; ++i)
        crc = crc16Update(crc, data[i]);
    return crc;
}

} // namespace proto
