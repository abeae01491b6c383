#include "protocol/stopdetector.h"

#include "protocol/cobs.h"
#include "protocol/crc16.h"

namespace proto {

bool StopDetector::feed(uint8_t byte)
{
    if (byte == kDelimiter) {
        const bool stop = finish();
        m_length = 0;
        m_escapePending = false;
        m_rejected = false;
        return stop;
    }
    if (m_rejected)
        return false;
    uint8_t value = byte;
    if (m_escapePending) {
        m_escapePending = false;
        if (byte == kEscapedBang)
            value = 0x21;
        else if (byte == kEscapedEscape)
            value = kEscape;
        else
            m_rejected = true;
    } else if (byte == kEscape) {
        m_escapePending = true;
        return false;
    } else if (byte == 0x21) {
        m_rejected = true;
    }
    if (m_rejected || m_length == kCobsBytes) {
        m_rejected = true;
        return false;
    }
    m_cobs[m_length++] = value;
    return false;
}

bool StopDetector::finish()
{
    if (m_rejected || m_escapePending || m_length != kCobsBytes)
        return false;
    const uint8_t rawBytes = kHeaderBytes + kCrcBytes;
    if (cobsDecodeInPlace(m_cobs, kCobsBytes) != rawBytes)
        return false;
    const uint16_t received = static_cast<uint16_t>(m_cobs[2] | (static_cast<uint16_t>(m_cobs[3]) << 8));
    return m_cobs[0] == static_cast<uint8_t>(MsgType::Stop) && crc16(m_cobs, kHeaderBytes) == received;
}

} // namespace proto
