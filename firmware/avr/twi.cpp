#include "twi.h"

#include <avr/io.h>
#include <util/twi.h>

namespace board {
namespace {

// One byte at 400 kHz takes 22.5 us; a poll of TWINT takes about 6 cycles, so 4000
// polls (~1.5 ms) is ample for one bus step and bounds a dead bus.
constexpr uint16_t kWaitPolls = 4000;

bool waitForTwint()
{
    for (uint16_t i = 0; i < kWaitPolls; ++i) {
        if (TWCR & _BV(TWINT))
            return true;
    }
    return false;
}

//! Starts the next bus step and waits for it; returns the TWI status or 0 on timeout.
uint8_t step(uint8_t control)
{
    TWCR = static_cast<uint8_t>(control | _BV(TWINT) | _BV(TWEN));
    return waitForTwint() ? TW_STATUS : 0;
}

void stop()
{
    TWCR = _BV(TWINT) | _BV(TWEN) | _BV(TWSTO);
}

bool start(uint8_t addressRw, uint8_t expectedAck)
{
    const uint8_t status = step(_BV(TWSTA));
    if (status != TW_START && status != TW_REP_START)
        return false;
    TWDR = addressRw;
    return step(0) == expectedAck;
}

bool writeByte(uint8_t byte)
{
    TWDR = byte;
    return step(0) == TW_MT_DATA_ACK;
}

} // namespace

void twiInit()
{
    TWSR = 0; // prescaler 1
    TWBR = static_cast<uint8_t>((F_CPU / kTwiClockHz - 16) / 2);
    TWCR = _BV(TWEN);
}

bool twiWriteRegister(uint8_t address, uint8_t reg, uint8_t value)
{
    const bool ok = start(static_cast<uint8_t>(address << 1 | TW_WRITE), TW_MT_SLA_ACK)
                    && writeByte(reg) && writeByte(value);
    stop();
    return ok;
}

bool twiReadRegisters(uint8_t address, uint8_t reg, uint8_t *data, uint8_t length)
{
    bool ok = start(static_cast<uint8_t>(address << 1 | TW_WRITE), TW_MT_SLA_ACK)
              && writeByte(reg)
              && start(static_cast<uint8_t>(address << 1 | TW_READ), TW_MR_SLA_ACK);
    for (uint8_t i = 0; ok && i < length; ++i) {
        const bool last = i + 1 == length;
        const uint8_t status = step(last ? 0 : _BV(TWEA));
        ok = status == (last ? TW_MR_DATA_NACK : TW_MR_DATA_ACK);
        data[i] = TWDR;
    }
    stop();
    return ok;
}

} // namespace board
