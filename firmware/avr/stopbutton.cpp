#include "stopbutton.h"

#include "clock.h"
#include "servo.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>
#include <util/delay.h>

namespace board {
namespace {

constexpr uint8_t kBit = kStopButtonBit;
static_assert(kStopButtonBit == PD2 && kStopButtonPort == 'D', "INT2 is PD2");
//! Time for the pull-up to charge the wire before the first read [us].
constexpr double kPullUpSettleUs = 20.0;

volatile bool s_edgeSeen = false;
volatile uint32_t s_lastEdgeMs = 0; // [ms] written by the INT2 ISR

bool pinHigh()
{
    return (PIND & _BV(kBit)) != 0;
}

} // namespace

void stopButtonInit()
{
    DDRD &= static_cast<uint8_t>(~_BV(kBit));
    PORTD |= _BV(kBit);
    _delay_us(kPullUpSettleUs);
    if (pinHigh())
        servoHold();
    EICRA = static_cast<uint8_t>((EICRA & ~(_BV(ISC21) | _BV(ISC20))) | _BV(ISC20)); // any edge
    EIFR = _BV(INTF2);
    EIMSK |= _BV(INT2);
}

bool stopButtonPressed()
{
    if (pinHigh())
        return true;
    bool recent = false;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        recent = s_edgeSeen && clockMillis() - s_lastEdgeMs < kStopButtonReleaseMs;
    }
    return recent;
}

} // namespace board

ISR(INT2_vect)
{
    // Any edge: the contact opened or is bouncing. Holding costs nothing if it was only
    // the release; missing a press would cost a face.
    board::servoHold();
    board::s_lastEdgeMs = board::clockMillis();
    board::s_edgeSeen = true;
}
