#pragma once
// The input format of the controller fuzzer (fuzz_controller.cpp) and its seed writer:
// a power-up byte (bit 0: the EEPROM holds a valid settings block, so every joint is
// configured from the start; else blank), then a sequence of operations, each an opcode
// byte (taken modulo kOpCount, so every input is a valid program) and its operands. A
// truncated last operation is dropped.
//
//   Frame  type u8, seq u8, length u8 (mod kMaxBodyBytes + 1), body: encoded by the real
//          encoder, so its CRC holds whatever the type and length
//   Raw    length u8, bytes: fed as they are (damaged, partial or hand-made frames)
//   Wait   ms u8: the clock advances ms + 1 milliseconds one at a time, servoTick() and
//          poll() every 20 ms, as the board's main loop does, and poll() every millisecond
//          of the servo period before the host-silence deadline while RUNNING
//   Board  bits u8: bit 0 IMU present, bit 1 transmit buffer full (replies are dropped)

#include "protocol/protocol.h"

#include <cstdint>
#include <vector>

namespace spoonbot::fuzz {

enum class Op : uint8_t { Frame = 0, Raw = 1, Wait = 2, Board = 3 };
constexpr uint8_t kOpCount = 4;
constexpr uint8_t kPowerUpStoredSettings = 0x01;
constexpr uint8_t kBoardImu = 0x01;
constexpr uint8_t kBoardTxFull = 0x02;

//! Writes operations in the format above (the seed corpus).
class OpWriter
{
public:
    explicit OpWriter(uint8_t powerUp) : m_bytes{powerUp} {}

    void frame(proto::MsgType type, uint8_t seq, const std::vector<uint8_t> &body = {})
    {
        m_bytes.push_back(static_cast<uint8_t>(Op::Frame));
        m_bytes.push_back(static_cast<uint8_t>(type));
        m_bytes.push_back(seq);
        m_bytes.push_back(static_cast<uint8_t>(body.size()));
        m_bytes.insert(m_bytes.end(), body.begin(), body.end());
    }
    void raw(const std::vector<uint8_t> &bytes)
    {
        m_bytes.push_back(static_cast<uint8_t>(Op::Raw));
        m_bytes.push_back(static_cast<uint8_t>(bytes.size()));
        m_bytes.insert(m_bytes.end(), bytes.begin(), bytes.end());
    }
    //! Advances the clock by `ms` [ms] in operations of at most 256 ms.
    void wait(uint32_t ms)
    {
        for (; ms > 0; ms -= ms > 256 ? 256 : ms) {
            m_bytes.push_back(static_cast<uint8_t>(Op::Wait));
            m_bytes.push_back(static_cast<uint8_t>((ms > 256 ? 256 : ms) - 1));
        }
    }
    void board(uint8_t bits)
    {
        m_bytes.push_back(static_cast<uint8_t>(Op::Board));
        m_bytes.push_back(bits);
    }
    const std::vector<uint8_t> &bytes() const { return m_bytes; }

private:
    std::vector<uint8_t> m_bytes;
};

} // namespace spoonbot::fuzz
