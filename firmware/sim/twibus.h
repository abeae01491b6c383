#pragma once
// The ATmega2560's TWI as bus master, in place of simavr 1.6's, which reports an
// acknowledged SLA+W as 0x28 instead of 0x18 and sets TWINT before a data byte has gone
// out. It takes over TWCR, TWSR and TWDR and follows the datasheet (chapter 24): writing
// TWINT = 1 starts the step TWSTA/TWSTO/TWEA and the state select; the step takes its
// bus time (SCL = F_CPU / (16 + 2·TWBR·4^TWPS); 9 SCL periods a byte, 1 a START), then
// TWSR holds its status code and TWINT is set. Polled use only: no TWI interrupt.

#include "eventlog.h"
#include "twidevice.h"

#include <sim_avr.h>

#include <cstdint>

namespace sim {

class TwiBus
{
public:
    //! Reports every START the firmware asks for to `log` ("twi"), answered or not.
    TwiBus(avr_t *avr, TwiDevice &device, EventLog &log) : m_avr(avr), m_device(device), m_log(log) {}

    //! Takes the TWI registers over from simavr's model.
    void attach();

private:
    enum class Phase { Idle, Started, Transmitting, Receiving, Refused };

    static void onControl(avr_t *avr, avr_io_addr_t address, std::uint8_t value, void *param);
    static void onStatusWrite(avr_t *avr, avr_io_addr_t address, std::uint8_t value, void *param);
    static void onData(avr_t *avr, avr_io_addr_t address, std::uint8_t value, void *param);
    static avr_cycle_count_t onStepDone(avr_t *avr, avr_cycle_count_t when, void *param);

    void control(std::uint8_t value);
    //! Starts a bus step of `sclPeriods`; at its end TWSR = `status`, TWINT set.
    void begin(std::uint8_t status, int sclPeriods, Phase next);
    void setStatus(std::uint8_t status);

    avr_t *m_avr = nullptr;
    TwiDevice &m_device;
    EventLog &m_log;
    Phase m_phase = Phase::Idle;
    Phase m_nextPhase = Phase::Idle;
    std::uint8_t m_nextStatus = 0;
    std::uint8_t m_received = 0;  //!< the byte a receive step puts in TWDR
    bool m_receiving = false;
};

} // namespace sim
