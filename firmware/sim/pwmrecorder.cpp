#include "pwmrecorder.h"

#include "avr/servopins.h"
#include "eventlog.h"

#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <cstdio>

namespace sim {

static_assert(sizeof board::kServoPins / sizeof board::kServoPins[0] == PwmRecorder::kJoints,
              "one recorded pin per servo");

namespace {
constexpr uint32_t kFrameUs = 20000;          //!< [us] servo frame of the firmware
constexpr uint32_t kTicksPerSecond = 2000000; //!< the firmware's pulse resolution, 0.5 us
constexpr int64_t kJitterCycles = 5;          //!< [cycles] simavr's edge timing slack
// A pin without a rising edge for this long has stopped pulsing [us].
constexpr uint32_t kSilenceUs = kFrameUs + 5000;
} // namespace

PwmRecorder::PwmRecorder(avr_t *avr, EventLog &log) : m_avr(avr), m_log(log) {}

bool PwmRecorder::attach()
{
    for (int joint = 0; joint < kJoints; ++joint) {
        const board::ServoPin &wiring = board::kServoPins[joint];
        avr_irq_t *irq = avr_io_getirq(m_avr, AVR_IOCTL_IOPORT_GETIRQ(wiring.port), wiring.bit);
        if (!irq) {
            std::fprintf(stderr, "spoonbot-sim: no IRQ for pin P%c%d\n", wiring.port, wiring.bit);
            return false;
        }
        Pin &pin = m_pins[static_cast<std::size_t>(joint)];
        pin.owner = this;
        pin.joint = joint;
        avr_irq_register_notify(irq, &PwmRecorder::onEdge, &pin);
    }
    return true;
}

void PwmRecorder::onEdge(avr_irq_t *, uint32_t value, void *param)
{
    Pin &pin = *static_cast<Pin *>(param);
    const uint64_t now = pin.owner->m_avr->cycle;
    const bool high = value != 0;
    if (high == pin.high)
        return;
    pin.high = high;
    if (high) {
        pin.riseCycle = now;
        return;
    }
    pin.lastRiseCycle = pin.riseCycle;
    pin.owner->m_log.pulse(pin.riseCycle, pin.joint, now - pin.riseCycle);
    // simavr runs timer events at instruction boundaries, so each edge may come up to 5
    // cycles late: widths within that of the reported one are the same firmware output.
    const auto width = static_cast<uint32_t>(now - pin.riseCycle);
    const int64_t change = int64_t{width} - int64_t{pin.widthTicks} * pin.owner->cyclesPerTick();
    if (pin.widthTicks == 0 || change > kJitterCycles || change < -kJitterCycles)
        pin.owner->report(pin, pin.riseCycle, width);
}

void PwmRecorder::checkSilence()
{
    const uint64_t silenceCycles = uint64_t{kSilenceUs} * m_avr->frequency / 1000000;
    const uint64_t frameCycles = uint64_t{kFrameUs} * m_avr->frequency / 1000000;
    for (Pin &pin : m_pins) {
        if (pin.widthTicks != 0 && !pin.high && m_avr->cycle - pin.lastRiseCycle > silenceCycles)
            report(pin, pin.lastRiseCycle + frameCycles, 0);
    }
}

double PwmRecorder::pulseUs(int joint) const
{
    return m_pins[static_cast<std::size_t>(joint)].widthTicks * 1e6 / kTicksPerSecond;
}

uint32_t PwmRecorder::cyclesPerTick() const
{
    return m_avr->frequency / kTicksPerSecond;
}

void PwmRecorder::report(Pin &pin, uint64_t atCycle, uint32_t widthCycles)
{
    pin.widthTicks = (widthCycles + cyclesPerTick() / 2) / cyclesPerTick();
    m_log.pwm(static_cast<double>(atCycle) * 1e6 / m_avr->frequency, pin.joint,
              pin.widthTicks * 1e6 / kTicksPerSecond);
}

} // namespace sim
