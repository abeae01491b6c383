#include "protocol/framedecoder.h"

#include "protocol/cobs.h"
#include "protocol/crc16.h"
#include "protocol/messages.h"

namespace proto {

FrameDecoder::Result FrameDecoder::feed(uint8_t byte)
{
    if (byte == kDelimiter) {
        const Result result = finishFrame();
        m_length = 0;
        m_escapePending = false;
        m_broken = false;
        m_overlong = false;
        return result;
    }
    if (m_broken || m_overlong)
        return Result::Pending; // discard up to the delimiter, then report once
    uint8_t value = byte;
    if (m_escapePending) {
        m_escapePending = false;
        if (byte == kEscapedBang) {
            value = 0x21;
        } else if (byte == kEscapedEscape) {
            value = kEscape;
        } else {
            m_broken = true;
            return Result::Pending;
        }
    } else if (byte == kEscape) {
        m_escapePending = true;
        return Result::Pending;
    } else if (byte == 0x21) {
        m_broken = true; // never sent by a valid encoder
        return Result::Pending;
    }
    if (m_length >= kMaxCobsFrameBytes) {
        m_overlong = true;
        return Result::Pending;
    }
    m_buffer[m_length++] = value;
    return Result::Pending;
}

FrameDecoder::Result FrameDecoder::fail(Code code)
{
    m_error = code;
    switch (code) {
    case Code::FrameCrc: ++m_crcErrors; break;
    case Code::FrameOverlong: ++m_overlongErrors; break;
    case Code::FrameCobs:
    case Code::FrameShort: ++m_framingErrors; break;
    default: ++m_messageErrors; break;
    }
    return Result::Error;
}

FrameDecoder::Result FrameDecoder::finishFrame()
{
    m_intact = false;
    if (m_overlong)
        return fail(Code::FrameOverlong);
    if (m_broken || m_escapePending)
        return fail(Code::FrameCobs);
    if (m_length == 0)
        return Result::Pending; // empty frame: a resynchronising delimiter
    const int16_t decoded = cobsDecodeInPlace(m_buffer, m_length);
    if (decoded < 0)
        return fail(Code::FrameCobs);
    if (decoded < kHeaderBytes + kCrcBytes)
        return fail(Code::FrameShort);
    const uint8_t payload = static_cast<uint8_t>(decoded - kCrcBytes);
    const uint16_t received = static_cast<uint16_t>(
        m_buffer[payload] | (static_cast<uint16_t>(m_buffer[payload + 1]) << 8));
    if (crc16(m_buffer, payload) != received)
        return fail(Code::FrameCrc);
    m_intact = true;
    m_frame.type = m_buffer[0];
    m_frame.seq = m_buffer[1];
    m_frame.body = m_buffer + kHeaderBytes;
    m_frame.bodyLength = static_cast<uint8_t>(payload - kHeaderBytes);
    const Code check = checkBody(m_frame.type, m_frame.body, m_frame.bodyLength);
    if (check != Code::Ok)
        return fail(check);
    m_error = Code::Ok;
    return Result::FrameReady;
}

} // namespace proto
