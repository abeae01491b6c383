#pragma once
// The wired STOP button on the emulated board (avr/stopbutton.h): a normally-closed
// contact from the pin to GND. Closed pulls the pin low; open (pressed, or its wire cut)
// leaves it to the AVR's internal pull-up, or floating low if the firmware forgot to turn
// it on, so a firmware without the pull-up fails the tests as it would fail on the bench.
// Edges are applied in emulated time and reported to the EventLog ("button").

#include <cstdint>

struct avr_t;
struct avr_irq_t;

namespace sim {

class EventLog;

class StopButtonPin
{
public:
    StopButtonPin(avr_t *avr, EventLog &log);

    //! Hooks the pin and its port registers; false (message on stderr) on failure.
    bool attach();

    //! Opens (true) or closes the contact now.
    void setOpen(bool open);
    //! A bouncing contact: `edges` changes `periodUs` apart from now on, the first one
    //! away from the present state (an odd count ends in the other state).
    void bounce(int edges, double periodUs);

private:
    static void onPortWrite(avr_irq_t *irq, uint32_t value, void *param);
    static void onDdrWrite(avr_irq_t *irq, uint32_t value, void *param);
    static uint64_t onBounceStep(avr_t *avr, uint64_t when, void *param);
    void toggle();
    void drive();

    avr_t *m_avr = nullptr;
    EventLog &m_log;
    avr_irq_t *m_pin = nullptr;
    uint8_t m_port = 0; //!< the port's PORT register (pull-ups of input pins)
    uint8_t m_ddr = 0;  //!< its DDR register
    bool m_open = false;
    int m_edgesLeft = 0;
    uint64_t m_periodCycles = 0;
};

} // namespace sim
