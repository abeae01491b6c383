#pragma once
// Consistent Overhead Byte Stuffing: removes every 0x00 from a block so that 0x00 can
// delimit frames. Portable, no heap.

#include <stdint.h>

namespace proto {

//! Streaming COBS encoder into a caller buffer: put() bytes, then finish().
class CobsWriter
{
public:
    CobsWriter(uint8_t *out, uint16_t capacity);
    void put(uint8_t byte);
    //! Length written [bytes], or 0 if the output did not fit.
    uint16_t finish();

private:
    void closeBlock();

    uint8_t *m_out = nullptr;
    uint16_t m_capacity = 0;  //!< [bytes]
    uint16_t m_codeIndex = 0; //!< where the current block's code byte goes
    uint16_t m_length = 0;    //!< [bytes] written so far, code slot included
    uint8_t m_code = 1;
    bool m_overflow = false;
};

//! Decodes `length` COBS bytes in place (the output is never longer than the input).
//! Returns the decoded length [bytes], or -1 when the input is not valid COBS
//! (a 0x00 byte or a block running past the end).
int16_t cobsDecodeInPlace(uint8_t *data, uint16_t length);

} // namespace proto
