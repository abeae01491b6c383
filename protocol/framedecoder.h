#pragma once
// Streaming frame decoder fed one wire byte at a time, with a fixed buffer. Each delimited
// frame yields exactly one result: a valid frame or an error code; empty frames are
// ignored. Never reads or writes outside its buffer, whatever the input.

#include "protocol/protocol.h"

#include <stdint.h>

namespace proto {

//! A decoded frame; `body` points into the decoder and stays valid until the next feed().
struct Frame
{
    uint8_t type = 0;
    uint8_t seq = 0;
    const uint8_t *body = nullptr;
    uint8_t bodyLength = 0; //!< [bytes]
};

class FrameDecoder
{
public:
    enum class Result : uint8_t { Pending, FrameReady, Error };

    //! Feeds one wire byte. FrameReady: frame() holds it; Error: error() says why.
    Result feed(uint8_t byte);

    const Frame &frame() const { return m_frame; }
    Code error() const { return m_error; }
    //! The last frame's CRC held, so frame().type and frame().seq are what the sender sent:
    //! true for FrameReady and for the errors found after the CRC (UNKNOWN_TYPE,
    //! BAD_LENGTH, BAD_COUNT; frame().body is then not to be unpacked).
    bool intact() const { return m_intact; }

    //! Error counters since construction [frames].
    uint16_t crcErrors() const { return m_crcErrors; }
    uint16_t framingErrors() const { return m_framingErrors; } //!< COBS, escape, short
    uint16_t overlongErrors() const { return m_overlongErrors; }
    uint16_t messageErrors() const { return m_messageErrors; } //!< type, length, count

private:
    Result finishFrame();
    Result fail(Code code);

    uint8_t m_buffer[kMaxCobsFrameBytes] = {};
    uint8_t m_length = 0;       //!< [bytes] unescaped COBS bytes so far
    bool m_escapePending = false;
    bool m_broken = false;      //!< bad escape or raw 0x21 seen in this frame
    bool m_overlong = false;
    Frame m_frame;
    Code m_error = Code::Ok;
    bool m_intact = false;
    uint16_t m_crcErrors = 0;
    uint16_t m_framingErrors = 0;
    uint16_t m_overlongErrors = 0;
    uint16_t m_messageErrors = 0;
};

} // namespace proto
