#pragma once
// Reports every TWI (I2C) transfer the firmware begins (its START condition) to the
// EventLog, so a test can see the IMU being read even when no sensor answers.

#include <cstdint>

struct avr_t;
struct avr_irq_t;

namespace sim {

class EventLog;

class TwiMonitor
{
public:
    TwiMonitor(avr_t *avr, EventLog &log);

    //! Hooks TWI0's output; false (message on stderr) when the MCU has none.
    bool attach();

private:
    static void onMessage(avr_irq_t *irq, uint32_t value, void *param);

    avr_t *m_avr = nullptr;
    EventLog &m_log;
};

} // namespace sim
