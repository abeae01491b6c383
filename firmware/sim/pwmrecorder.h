#pragma once
// Measures the pulse each servo pin really produces, from the pin's edges as simavr's
// timer compare outputs drive them, and reports every change of width (and every single
// pulse, for the every-pulse CSV) to the EventLog.

#include <array>
#include <cstdint>

struct avr_t;
struct avr_irq_t;

namespace sim {

class EventLog;

class PwmRecorder
{
public:
    static constexpr int kJoints = 5;

    PwmRecorder(avr_t *avr, EventLog &log);

    //! Hooks the servo pins of servopins.h; false (message on stderr) on failure.
    bool attach();

    //! Reports "no pulse" for pins silent for longer than one frame; call often.
    void checkSilence();

    //! The width `joint` pulses now, as last reported [us]; 0 while it does not pulse.
    double pulseUs(int joint) const;

private:
    struct Pin
    {
        PwmRecorder *owner = nullptr;
        int joint = 0;
        bool high = false;
        uint64_t riseCycle = 0;     //!< [cycles] start of the current/last pulse
        uint64_t lastRiseCycle = 0; //!< [cycles] start of the last complete pulse
        uint32_t widthTicks = 0;    //!< [0.5 us] last reported width, 0 = no pulse
    };

    static void onEdge(avr_irq_t *irq, uint32_t value, void *param);
    uint32_t cyclesPerTick() const; //!< CPU cycles per 0.5 us pulse tick
    void report(Pin &pin, uint64_t atCycle, uint32_t widthCycles);

    avr_t *m_avr = nullptr;
    EventLog &m_log;
    std::array<Pin, kJoints> m_pins{};
};

} // namespace sim
