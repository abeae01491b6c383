#include "protocol/cobs.h"

namespace proto {

CobsWriter::CobsWriter(uint8_t *out, uint16_t capacity)
    : m_out(out), m_capacity(capacity), m_length(1), m_overflow(capacity == 0)
{
}

void CobsWriter::closeBlock()
{
    if (!m_overflow)
        m_out[m_codeIndex] = m_code;
    m_codeIndex = m_length++;
    m_code = 1;
    m_overflow = m_overflow || m_codeIndex >= m_capacity;
}

void CobsWriter::put(uint8_t byte)
{
    // A full block (code 0xFF, 254 data bytes) carries no implied zero; it is closed only
    // when more input follows, so that the encoding is the canonical one.
    if (m_code == 0xFF)
        closeBlock();
    if (byte == 0) {
        closeBlock();
        return;
    }
    if (m_length >= m_capacity)
        m_overflow = true;
    if (!m_overflow)
        m_out[m_length] = byte;
    ++m_length;
    ++m_code;
}

uint16_t CobsWriter::finish()
{
    if (m_overflow)
        return 0;
    m_out[m_codeIndex] = m_code;
    return m_length;
}

int16_t cobsDecodeInPlace(uint8_t *data, uint16_t length)
{
    uint16_t read = 0;
    uint16_t write = 0;
    while (read < length) {
        const uint8_t code = data[read++];
        if (code == 0 || read + code - 1 > length)
            return -1;
        for (uint8_t i = 1; i < code; ++i) {
            if (data[read] == 0)
                return -1;
            data[write++] = data[read++];
        }
        // Every block but a full one ends in a zero, except the frame's last block.
        if (code != 0xFF && read < length)
            data[write++] = 0;
    }
    return static_cast<int16_t>(write);
}

} // namespace proto
