#include "serial.h"

#include "clock.h"
#include "servo.h"

#include "protocol/stopdetector.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace board {
namespace {

// 256-entry rings with uint8_t indexes wrap for free. One slot stays empty so that
// head == tail means "empty". Only the index the ISR writes is volatile.
static_assert(kSerialRxBufferBytes == 256 && kSerialTxBufferBytes == 256,
              "the ring indexes are uint8_t");

uint8_t s_rxBuffer[kSerialRxBufferBytes];
volatile uint8_t s_rxHead = 0; // written by the RX ISR
uint8_t s_rxTail = 0;          // written by the main loop
volatile uint32_t s_lastRxMs = 0; // [ms] written by the RX ISR
proto::StopDetector s_stopDetector; // used by the RX ISR only

uint8_t s_txBuffer[kSerialTxBufferBytes];
uint8_t s_txHead = 0;          // written by the main loop
volatile uint8_t s_txTail = 0; // written by the UDRE ISR

constexpr uint32_t kBaud = 115200;
// Double speed (U2X0) as the Arduino core does: UBRR 16 gives 117647 baud (+2.1 %).
constexpr uint16_t kUbrr = static_cast<uint16_t>((F_CPU / 8 + kBaud / 2) / kBaud - 1);

} // namespace

void serialInit()
{
    UBRR0H = static_cast<uint8_t>(kUbrr >> 8);
    UBRR0L = static_cast<uint8_t>(kUbrr);
    UCSR0A = _BV(U2X0);
    UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); // 8N1
    UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
}

int16_t serialRead()
{
    if (s_rxTail == s_rxHead)
        return -1;
    const uint8_t byte = s_rxBuffer[s_rxTail];
    s_rxTail = static_cast<uint8_t>(s_rxTail + 1);
    return byte;
}

uint16_t serialTxSpace()
{
    const uint8_t used = static_cast<uint8_t>(s_txHead - s_txTail);
    return static_cast<uint16_t>(kSerialTxBufferBytes - 1 - used);
}

bool serialWrite(const uint8_t *data, uint16_t length)
{
    if (length > serialTxSpace())
        return false;
    for (uint16_t i = 0; i < length; ++i) {
        s_txBuffer[s_txHead] = data[i];
        s_txHead = static_cast<uint8_t>(s_txHead + 1);
    }
    UCSR0B |= _BV(UDRIE0);
    return true;
}

uint32_t serialLastRxMillis()
{
    uint32_t ms = 0;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { ms = s_lastRxMs; }
    return ms;
}

} // namespace board

using namespace board;

ISR(USART0_RX_vect)
{
    const uint8_t byte = UDR0;
    s_lastRxMs = clockMillis(); // interrupts are off here: the atomic read restores that
    // STOP holds the servos here, not when the main loop gets to the frame (servo.h).
    if (s_stopDetector.feed(byte))
        servoHold();
    const uint8_t next = static_cast<uint8_t>(s_rxHead + 1);
    // A full ring drops the byte: the host's flow control must prevent this, and the
    // frame CRC turns any loss into a NAK rather than a wrong motion.
    if (next != s_rxTail) {
        s_rxBuffer[s_rxHead] = byte;
        s_rxHead = next;
    }
}

ISR(USART0_UDRE_vect)
{
    // Emptiness is checked on entry, so a race between serialWrite() enabling UDRIE0 and
    // this ISR disabling it can never send a stale byte.
    const uint8_t tail = s_txTail;
    if (tail == s_txHead) {
        UCSR0B &= static_cast<uint8_t>(~_BV(UDRIE0));
        return;
    }
    UDR0 = s_txBuffer[tail];
    s_txTail = static_cast<uint8_t>(tail + 1);
}
