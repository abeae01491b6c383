#pragma once
// UART0 (USB on the Mega) at 115200 baud 8N1, interrupt driven, GRBL style: the RX
// interrupt fills a static ring, the UDRE interrupt drains another. Nothing blocks.
// The RX interrupt also recognises a STOP frame (protocol/stopdetector.h) and holds the
// servos on its last byte.

#include <stdint.h>

namespace board {

//! Receive ring size [bytes].
constexpr uint16_t kSerialRxBufferBytes = 256;
//! Bytes the receive ring holds (one slot stays empty); the host's window [bytes].
constexpr uint16_t kSerialRxCapacityBytes = kSerialRxBufferBytes - 1;
//! Transmit ring size [bytes].
constexpr uint16_t kSerialTxBufferBytes = 256;

void serialInit();

//! Next received byte, or -1 when none is waiting.
int16_t serialRead();

//! clockMillis() when the newest byte arrived (taken in the receive interrupt) [ms].
uint32_t serialLastRxMillis();

//! Queues all `length` bytes or none of them; returns false if they did not fit.
bool serialWrite(const uint8_t *data, uint16_t length);

//! Free space in the transmit ring [bytes].
uint16_t serialTxSpace();

} // namespace board
