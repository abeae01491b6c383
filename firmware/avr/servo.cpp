#include "servo.h"

#include <avr/interrupt.h>
#include <avr/io.h>
#include <util/atomic.h>

namespace board {
namespace {

// The compare unit behind each entry of kServoPins.
struct CompareUnit
{
    volatile uint16_t *ocr;  // double-buffered in PWM mode: latched at BOTTOM
    volatile uint8_t *tccrA; // holds the COMnx1 bit that connects the pin
    uint8_t comBit;          // COMnx1: clear on match, set at BOTTOM (non-inverting)
};

const CompareUnit kUnits[kServoCount] = {
    {&OCR3B, &TCCR3A, _BV(COM3B1)},
    {&OCR3C, &TCCR3A, _BV(COM3C1)},
    {&OCR3A, &TCCR3A, _BV(COM3A1)},
    {&OCR1A, &TCCR1A, _BV(COM1A1)},
    {&OCR1B, &TCCR1A, _BV(COM1B1)},
};
static_assert(kServoPins[0].bit == PE4 && kServoPins[1].bit == PE5 && kServoPins[2].bit == PE3
                  && kServoPins[3].bit == PB5 && kServoPins[4].bit == PB6,
              "kUnits must follow the wiring in servopins.h");

volatile uint8_t *portOf(const ServoPin &pin)
{
    return pin.port == 'E' ? &PORTE : &PORTB;
}

volatile uint8_t *ddrOf(const ServoPin &pin)
{
    return pin.port == 'E' ? &DDRE : &DDRB;
}

volatile uint8_t s_framesPending = 0;
// Requested widths [0.5 us ticks], 0 = no pulse. The COMPC interrupt applies them at the
// end of the frame, after every pulse has ended: connecting a pin mid-pulse would emit a
// truncated pulse (a jerk toward another angle), disconnecting one would cut the last
// short. Written there, an OCR value also takes effect at the same next frame whether
// or not the part double-buffers OCR (the ATmega2560 does, simavr does not).
uint16_t s_pulseHalfMicros[kServoCount] = {};
// A hold keeps the widths last applied: COMPC applies nothing while it is set. Applying
// as late as possible is what makes a hold latched anywhere in a frame reach the very
// next frame, so no frame starting more than kApplyLead after a hold has a new width.
volatile bool s_held = false;
volatile bool s_applied = true; // the widths last requested have been applied

constexpr uint16_t kTop = kServoFrameHalfMicros - 1;
static_assert(kApplyLeadHalfMicros >= 200, "COMPC must finish before the frame ends, whatever ISR delays it");
//! When requested widths are applied [0.5 us ticks after the frame start].
constexpr uint16_t kApplyAtHalfMicros = kServoFrameHalfMicros - kApplyLeadHalfMicros;
static_assert(kApplyAtHalfMicros > kServoMaxPulseHalfMicros, "applied after the longest pulse");

} // namespace

void servoInit()
{
    for (const ServoPin &pin : kServoPins) {
        *portOf(pin) &= static_cast<uint8_t>(~_BV(pin.bit));
        *ddrOf(pin) |= static_cast<uint8_t>(_BV(pin.bit));
    }

    // Hold both prescalers in reset while configuring so the two timers start in step
    // and every joint's frame begins within a few cycles of the others.
    GTCCR = _BV(TSM) | _BV(PSRSYNC);
    // Mode 14: WGM13:0 = 1110, fast PWM with TOP = ICRn. Outputs stay disconnected
    // (COM bits 0) until a pulse is requested.
    TCCR1A = _BV(WGM11);
    TCCR3A = _BV(WGM31);
    ICR1 = kTop;
    ICR3 = kTop;
    TCNT1 = 0;
    TCNT3 = 0;
    OCR1C = kApplyAtHalfMicros; // OC1C (pin 13) stays disconnected: only the interrupt
    TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS11);
    TCCR3B = _BV(WGM33) | _BV(WGM32) | _BV(CS31);
    TIMSK1 = _BV(TOIE1) | _BV(OCIE1C); // overflow at TOP marks a frame start
    GTCCR = 0;
}

void servoSetPulse(uint8_t joint, uint16_t halfMicros)
{
    if (joint >= kServoCount)
        return;
    if (halfMicros > kServoMaxPulseHalfMicros)
        halfMicros = kServoMaxPulseHalfMicros;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        s_pulseHalfMicros[joint] = halfMicros;
        s_applied = false;
    }
}

void servoHold()
{
    s_held = true;
}

void servoRelease()
{
    s_held = false;
}

bool servoHeld()
{
    return s_held;
}

bool servoLastApplied()
{
    return s_applied;
}

bool servoTakeFrame()
{
    bool taken = false;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        if (s_framesPending > 0) {
            s_framesPending = s_framesPending - 1;
            taken = true;
        }
    }
    return taken;
}

} // namespace board

ISR(TIMER1_OVF_vect)
{
    if (board::s_framesPending < 255)
        board::s_framesPending = board::s_framesPending + 1;
}

ISR(TIMER1_COMPC_vect)
{
    using namespace board;
    if (s_held)
        return;
    s_applied = true;
    for (uint8_t joint = 0; joint < kServoCount; ++joint) {
        const CompareUnit &unit = kUnits[joint];
        const uint16_t halfMicros = s_pulseHalfMicros[joint];
        if (halfMicros != 0) {
            // High for OCR + 1 ticks: set at BOTTOM, cleared after the match.
            *unit.ocr = static_cast<uint16_t>(halfMicros - 1);
            *unit.tccrA |= unit.comBit;
        } else {
            // OCR = 0 would still give a 0.5 us spike each frame: disconnect the pin.
            *unit.tccrA &= static_cast<uint8_t>(~unit.comBit);
            *portOf(kServoPins[joint]) &= static_cast<uint8_t>(~_BV(kServoPins[joint].bit));
        }
    }
}
