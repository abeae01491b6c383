#pragma once
// Frame encoder: type, seq, body and CRC → COBS → escape → delimiter, written into a
// caller buffer. Portable (no heap).

#include "protocol/protocol.h"

#include <stdint.h>

namespace proto {

//! Writes the wire frame of (type, seq, body) into `out` [capacity bytes].
//! Returns its length including the trailing 0x00 [bytes], or 0 if it did not fit or the
//! body is longer than kMaxBodyBytes.
uint16_t encodeFrame(MsgType type, uint8_t seq, const uint8_t *body, uint8_t bodyLength,
                     uint8_t *out, uint16_t capacity);

//! Packs a typed message (messages.h) and encodes it; 0 if it did not fit.
template <typename Message>
uint16_t encodeMessage(const Message &message, uint8_t seq, uint8_t *out, uint16_t capacity)
{
    uint8_t body[kMaxBodyBytes];
    const uint8_t length = message.pack(body);
    return encodeFrame(Message::kType, seq, body, length, out, capacity);
}

} // namespace proto
