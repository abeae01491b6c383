#include "twimonitor.h"

#include "eventlog.h"

#include <avr_twi.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <cstdint>
#include <cstdio>

namespace sim {

TwiMonitor::TwiMonitor(avr_t *avr, EventLog &log) : m_avr(avr), m_log(log) {}

bool TwiMonitor::attach()
{
    avr_irq_t *irq = avr_io_getirq(m_avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT);
    if (!irq) {
        std::fprintf(stderr, "spoonbot-sim: the MCU has no TWI\n");
        return false;
    }
    avr_irq_register_notify(irq, &TwiMonitor::onMessage, this);
    return true;
}

void TwiMonitor::onMessage(avr_irq_t *, uint32_t value, void *param)
{
    auto &monitor = *static_cast<TwiMonitor *>(param);
    avr_twi_msg_irq_t message;
    message.u.v = value;
    if (message.u.twi.msg & TWI_COND_START)
        monitor.m_log.twiStart(static_cast<double>(monitor.m_avr->cycle) * 1e6 / monitor.m_avr->frequency);
}

} // namespace sim
