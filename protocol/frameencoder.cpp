#include "protocol/frameencoder.h"

#include "protocol/cobs.h"
#include "protocol/crc16.h"

namespace proto {
namespace {

bool needsEscape(uint8_t byte) { return byte == 0x21 || byte == kEscape; }

//! Escapes `length` bytes in place, growing from the back; returns the new length
//! [bytes] or 0 if it exceeds `capacity`.
uint16_t escapeInPlace(uint8_t *data, uint16_t length, uint16_t capacity)
{
    uint16_t specials = 0;
    for (uint16_t i = 0; i < length; ++i)
        specials = static_cast<uint16_t>(specials + (needsEscape(data[i]) ? 1 : 0));
    const uint16_t escaped = static_cast<uint16_t>(length + specials);
    if (escaped > capacity)
        return 0;
    uint16_t write = escaped;
    for (uint16_t read = length; read-- > 0;) {
        const uint8_t byte = data[read];
        if (needsEscape(byte)) {
            data[--write] = byte == kEscape ? kEscapedEscape : kEscapedBang;
            data[--write] = kEscape;
        } else {
            data[--write] = byte;
        }
    }
    return escaped;
}

} // namespace

uint16_t encodeFrame(MsgType type, uint8_t seq, const uint8_t *body, uint8_t bodyLength,
                     uint8_t *out, uint16_t capacity)
{
    if (bodyLength > kMaxBodyBytes || capacity == 0)
        return 0;
    const uint8_t header[kHeaderBytes] = {static_cast<uint8_t>(type), seq};
    const uint16_t crc = crc16(body, bodyLength, crc16(header, kHeaderBytes));

    // One byte is kept back for the delimiter.
    CobsWriter cobs(out, static_cast<uint16_t>(capacity - 1));
    for (uint8_t i = 0; i < kHeaderBytes; ++i)
        cobs.put(header[i]);
    for (uint8_t i = 0; i < bodyLength; ++i)
        cobs.put(body[i]);
    cobs.put(static_cast<uint8_t>(crc & 0xFF));
    cobs.put(static_cast<uint8_t>(crc >> 8));
    const uint16_t cobsLength = cobs.finish();
    if (cobsLength == 0)
        return 0;
    const uint16_t length = escapeInPlace(out, cobsLength, static_cast<uint16_t>(capacity - 1));
    if (length == 0)
        return 0;
    out[length] = kDelimiter;
    return static_cast<uint16_t>(length + 1);
}

} // namespace proto
