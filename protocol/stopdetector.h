#pragma once
// Recognises a STOP frame byte by byte, small and fast enough for the receive interrupt,
// so the board can hold the servos the moment STOP's last byte arrives instead of when
// the main loop decodes it. Only a whole, CRC-valid STOP frame between two delimiters
// counts (PROTOCOL.md, "STOP in the receive interrupt"); the full FrameDecoder still
// decodes and answers the same frame. Portable, no heap.

#include "protocol/protocol.h"

#include <stdint.h>

namespace proto {

class StopDetector
{
public:
    //! Feeds one wire byte; true when it is the delimiter ending a valid STOP frame.
    bool feed(uint8_t byte);

private:
    //! COBS bytes of a body-less frame: type, seq and CRC plus one code byte [bytes].
    static const uint8_t kCobsBytes = kHeaderBytes + kCrcBytes + 1;

    bool finish();

    uint8_t m_cobs[kCobsBytes] = {};
    uint8_t m_length = 0;        //!< [bytes] unescaped COBS bytes so far
    bool m_escapePending = false;
    bool m_rejected = false;     //!< longer than a STOP, or a bad escape: not a STOP
};

} // namespace proto
