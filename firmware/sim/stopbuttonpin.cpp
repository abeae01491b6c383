#include "stopbuttonpin.h"

#include "avr/stopbutton.h"
#include "eventlog.h"

#include <avr_ioport.h>
#include <sim_avr.h>
#include <sim_cycle_timers.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <cstdio>

namespace sim {

StopButtonPin::StopButtonPin(avr_t *avr, EventLog &log) : m_avr(avr), m_log(log) {}

bool StopButtonPin::attach()
{
    const char port = board::kStopButtonPort;
    m_pin = avr_io_getirq(m_avr, AVR_IOCTL_IOPORT_GETIRQ(port), board::kStopButtonBit);
    avr_irq_t *portReg = avr_io_getirq(m_avr, AVR_IOCTL_IOPORT_GETIRQ(port), IOPORT_IRQ_REG_PORT);
    avr_irq_t *ddrReg = avr_io_getirq(m_avr, AVR_IOCTL_IOPORT_GETIRQ(port), IOPORT_IRQ_DIRECTION_ALL);
    if (!m_pin || !portReg || !ddrReg) {
        std::fprintf(stderr, "spoonbot-sim: no IRQ for the STOP button pin P%c%d\n", port,
                     board::kStopButtonBit);
        return false;
    }
    // Unfiltered, so every drive() reaches the PIN register: an AVR reset clears the
    // register but not the IRQ's value, and a filtered raise of the same level would
    // leave the pin reading low after the reset.
    m_pin->flags &= ~IRQ_FLAG_FILTERED;
    avr_irq_register_notify(portReg, &StopButtonPin::onPortWrite, this);
    avr_irq_register_notify(ddrReg, &StopButtonPin::onDdrWrite, this);
    avr_ioport_state_t state{};
    avr_ioctl(m_avr, AVR_IOCTL_IOPORT_GETSTATE(port), &state);
    m_port = static_cast<uint8_t>(state.port);
    m_ddr = static_cast<uint8_t>(state.ddr);
    drive();
    return true;
}

void StopButtonPin::setOpen(bool open)
{
    avr_cycle_timer_cancel(m_avr, &StopButtonPin::onBounceStep, this);
    m_edgesLeft = 0;
    m_open = open;
    m_log.button(static_cast<double>(m_avr->cycle) * 1e6 / m_avr->frequency, m_open);
    drive();
}

void StopButtonPin::bounce(int edges, double periodUs)
{
    avr_cycle_timer_cancel(m_avr, &StopButtonPin::onBounceStep, this);
    m_edgesLeft = edges;
    m_periodCycles = static_cast<uint64_t>(periodUs * m_avr->frequency / 1e6);
    toggle();
    if (m_edgesLeft > 0)
        avr_cycle_timer_register(m_avr, m_periodCycles, &StopButtonPin::onBounceStep, this);
}

void StopButtonPin::toggle()
{
    --m_edgesLeft;
    m_open = !m_open;
    m_log.button(static_cast<double>(m_avr->cycle) * 1e6 / m_avr->frequency, m_open);
    drive();
}

uint64_t StopButtonPin::onBounceStep(avr_t *, uint64_t when, void *param)
{
    auto *self = static_cast<StopButtonPin *>(param);
    self->toggle();
    return self->m_edgesLeft > 0 ? when + self->m_periodCycles : 0;
}

// The written value, not the register: simavr may notify before it stores it.
void StopButtonPin::onPortWrite(avr_irq_t *, uint32_t value, void *param)
{
    auto *self = static_cast<StopButtonPin *>(param);
    self->m_port = static_cast<uint8_t>(value);
    self->drive();
}

void StopButtonPin::onDdrWrite(avr_irq_t *, uint32_t value, void *param)
{
    auto *self = static_cast<StopButtonPin *>(param);
    self->m_ddr = static_cast<uint8_t>(value);
    self->drive();
}

void StopButtonPin::drive()
{
    const uint8_t mask = static_cast<uint8_t>(1u << board::kStopButtonBit);
    const bool pullUp = (m_port & mask) && !(m_ddr & mask);
    const bool high = m_open && pullUp;
    // As the external level of the pin, so a write to the port register (which simavr
    // answers by driving the pull-up value) cannot override the closed contact.
    avr_ioport_external_t external{};
    external.name = board::kStopButtonPort;
    external.mask = mask;
    external.value = high ? mask : 0;
    avr_ioctl(m_avr, AVR_IOCTL_IOPORT_SET_EXTERNAL(board::kStopButtonPort), &external);
    avr_raise_irq(m_pin, high ? 1 : 0);
}

} // namespace sim
