#pragma once
// Timeouts and sizes of the host side of the link, each with its unit. The protocol's own
// constants (servo period, host timeout, reply timeout) are proto::k... in protocol.h.

#include <cstddef>
#include <cstdint>

namespace spoonbot::link {

//! The board resets when the port opens; its bootloader runs 1–3 s before HELLO [ms].
inline constexpr std::int64_t kHelloTimeoutMs = 4000;
//! When to ask for HELLO if it did not come by itself [ms after opening]; then every
//! kHelloRequestIntervalMs. Not earlier: bytes keep some bootloaders waiting.
inline constexpr std::int64_t kFirstHelloRequestMs = 2000;
inline constexpr std::int64_t kHelloRequestIntervalMs = 1000;
//! The link's housekeeping period (timeouts, streaming, heartbeats) [ms].
inline constexpr int kServiceIntervalMs = 10;
//! A HEARTBEAT goes out when nothing else was sent for this long [ms]; half the
//! protocol's 100 ms interval, so one lost heartbeat never reaches the 300 ms host timeout.
inline constexpr std::int64_t kHeartbeatIdleMs = 50;
//! No valid frame from the firmware for this long while connected = it is gone [ms].
inline constexpr std::int64_t kFirmwareSilenceMs = 1000;
//! Setpoints the firmware must have buffered before START [setpoints] (0.5 s at 20 ms).
inline constexpr std::size_t kPrefillSetpoints = 25;
//! Bytes of the receive window kept free for STOP, which never waits for credit [bytes].
inline constexpr std::uint16_t kStopReserveBytes = 16;
//! Times a command (START, STOP, CONFIG...) is sent before its loss is an error.
inline constexpr int kCommandAttempts = 5;
//! Longest plan: setpoint sequence numbers are u16 and compared within half the range.
inline constexpr std::size_t kMaxPlanSetpoints = 32767;
//! How far a plan's first setpoint may be from where a powered arm holds [deg].
inline constexpr double kStartToleranceDeg = 0.5;

} // namespace spoonbot::link
