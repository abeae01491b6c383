#pragma once
// Little-endian field writer and reader over a byte buffer (message pack/unpack).

#include <stdint.h>

namespace proto {

class ByteWriter
{
public:
    explicit ByteWriter(uint8_t *out) : m_out(out) {}
    void u8(uint8_t value) { m_out[m_length++] = value; }
    void i8(int8_t value) { u8(static_cast<uint8_t>(value)); }
    void u16(uint16_t value)
    {
        u8(static_cast<uint8_t>(value & 0xFF));
        u8(static_cast<uint8_t>(value >> 8));
    }
    void i16(int16_t value) { u16(static_cast<uint16_t>(value)); }
    void u32(uint32_t value)
    {
        u16(static_cast<uint16_t>(value & 0xFFFF));
        u16(static_cast<uint16_t>(value >> 16));
    }
    uint8_t length() const { return m_length; } //!< [bytes] written

private:
    uint8_t *m_out = nullptr;
    uint8_t m_length = 0;
};

class ByteReader
{
public:
    explicit ByteReader(const uint8_t *in) : m_in(in) {}
    uint8_t u8() { return m_in[m_offset++]; }
    int8_t i8() { return static_cast<int8_t>(u8()); }
    uint16_t u16()
    {
        const uint16_t low = u8();
        return static_cast<uint16_t>(low | (static_cast<uint16_t>(u8()) << 8));
    }
    int16_t i16() { return static_cast<int16_t>(u16()); }
    uint32_t u32()
    {
        const uint32_t low = u16();
        return low | (static_cast<uint32_t>(u16()) << 16);
    }

private:
    const uint8_t *m_in = nullptr;
    uint8_t m_offset = 0;
};

} // namespace proto
