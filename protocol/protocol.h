#pragma once
// Constants of the spoonbot wire protocol (PROTOCOL.md). Portable: compiled by avr-g++ 5.4
// (gnu++14, no STL) for the firmware and by the host compiler for the link.

#include <stdint.h>

namespace proto {

const uint8_t kProtocolVersion = 2; //!< 2: STOP held in the receive interrupt, STOP button
const uint8_t kJointCount = 5;

const uint8_t kServoPeriodMs = 20;         //!< [ms] one setpoint per period
const uint16_t kHeartbeatIntervalMs = 100; //!< [ms] the host sends at least this often
const uint16_t kHostTimeoutMs = 300;       //!< [ms] host silence while RUNNING → FAULT
const uint16_t kLinkTimeoutMs = 1000;      //!< [ms] "connected" = a valid frame this recently
const uint8_t kStatusIntervalTicks = 5;    //!< [servo periods] STATUS rate (100 ms)
const uint16_t kReplyTimeoutMs = 100;      //!< [ms] host: an unanswered frame counts lost

const uint8_t kMaxSetpointsPerFrame = 8;
const uint8_t kSetpointBytes = 2 * kJointCount; //!< [bytes] one setpoint on the wire
const uint8_t kHeaderBytes = 2;                 //!< type + seq
const uint8_t kCrcBytes = 2;
const uint8_t kMaxBodyBytes = 3 + kMaxSetpointsPerFrame * kSetpointBytes; //!< SETPOINTS
const uint8_t kMaxRawFrameBytes = kHeaderBytes + kMaxBodyBytes + kCrcBytes;
const uint8_t kMaxCobsFrameBytes = kMaxRawFrameBytes + 1; //!< raw < 254: one code byte

//! Escape layer applied after COBS so that '!' (0x21) never reaches the wire.
const uint8_t kEscape = 0x7D;
const uint8_t kEscapedBang = 0x01;   //!< 0x7D 0x01 stands for 0x21
const uint8_t kEscapedEscape = 0x02; //!< 0x7D 0x02 stands for 0x7D
const uint8_t kDelimiter = 0x00;

//! Worst-case wire size of a frame with `bodyBytes` of body [bytes]: every COBS byte
//! escaped, plus the delimiter.
constexpr uint16_t maxWireBytes(uint16_t bodyBytes)
{
    return static_cast<uint16_t>(
        2 * (kHeaderBytes + bodyBytes + kCrcBytes + 1 + (kHeaderBytes + bodyBytes + kCrcBytes) / 254)
        + 1);
}
const uint16_t kMaxWireFrameBytes = maxWireBytes(kMaxBodyBytes);

enum class MsgType : uint8_t {
    HelloRequest = 0x10,
    Config = 0x11,
    Setpoints = 0x12,
    Start = 0x13,
    Pause = 0x14,
    Resume = 0x15,
    Stop = 0x16,
    Clear = 0x17,
    Heartbeat = 0x18,
    Hello = 0x80,
    Ack = 0x81,
    Nak = 0x82,
    ConfigAck = 0x83,
    Status = 0x84,
};

//! NAK error and STATUS fault codes: the published table of PROTOCOL.md.
enum class Code : uint8_t {
    Ok = 0,
    FrameCrc = 1,
    FrameCobs = 2,
    FrameOverlong = 3,
    FrameShort = 4,
    UnknownType = 5,
    BadLength = 6,
    BadCount = 7,
    SeqReplay = 8,
    SeqGap = 9,
    BufferFull = 10,
    NotConfigured = 11,
    Stopped = 12,
    Faulted = 13,
    Busy = 14,
    BadState = 15,
    BufferEmpty = 16,
    ConfigJoint = 17,
    ConfigPulse = 18,
    ConfigScale = 19,
    ConfigDirection = 20,
    ConfigAngle = 21,
    ConfigVelocity = 22,
    StopButton = 23,
    HostSilent = 32,
};

//! Stable lowercase name of a code, e.g. "seq_replay" (logs, UI).
const char *codeName(Code code);

enum class State : uint8_t {
    Idle = 0,
    Running = 1,
    Paused = 2,
    Stopped = 3,
    Fault = 4,
};

//! STATUS flags bits.
const uint8_t kFlagConfigured = 0x01;
const uint8_t kFlagImuOk = 0x02;
const uint8_t kFlagStarved = 0x04;
const uint8_t kFlagServosPowered = 0x08;
const uint8_t kFlagStopLatched = 0x10;
const uint8_t kFlagStopButton = 0x20; //!< the wired STOP button is pressed (or its wire cut)

const uint8_t kNoJoint = 0xFF;

} // namespace proto
