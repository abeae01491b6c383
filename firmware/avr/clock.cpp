#include "clock.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace board {
namespace {

volatile uint32_t s_millis = 0;

// 16 MHz / 64 / 250 = 1 kHz.
constexpr uint8_t kTimer0Top = 249;

} // namespace

void clockInit()
{
    TCCR0A = _BV(WGM01); // CTC, OC0A (pin 13) disconnected
    OCR0A = kTimer0Top;
    TIMSK0 = _BV(OCIE0A);
    TCCR0B = _BV(CS01) | _BV(CS00); // prescaler 64
}

uint32_t clockMillis()
{
    uint32_t now;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { now = s_millis; }
    return now;
}

} // namespace board

ISR(TIMER0_COMPA_vect)
{
    board::s_millis = board::s_millis + 1;
}
