#include "twibus.h"

#include <sim_cycle_timers.h>

#include <utility>

namespace sim {

namespace {

// ATmega2560 TWI registers and TWCR bits.
constexpr avr_io_addr_t kTwbr = 0xB8, kTwsr = 0xB9, kTwdr = 0xBB, kTwcr = 0xBC;
constexpr std::uint8_t kTwint = 0x80, kTwea = 0x40, kTwsta = 0x20, kTwsto = 0x10, kTwen = 0x04;
constexpr std::uint8_t kPrescalerBits = 0x03;
// Status codes (datasheet tables 24-2 and 24-3).
constexpr std::uint8_t kStart = 0x08, kRepeatedStart = 0x10, kSlaWAck = 0x18, kSlaWNack = 0x20,
                       kDataAck = 0x28, kDataNack = 0x30, kSlaRAck = 0x40, kSlaRNack = 0x48,
                       kReadAck = 0x50, kReadNack = 0x58, kNoState = 0xF8;

} // namespace

void TwiBus::attach()
{
    const auto take = [this](avr_io_addr_t address, avr_io_write_t write) {
        auto &io = m_avr->io[AVR_DATA_TO_IO(address)];
        io.w.c = write;
        io.w.param = this;
        io.r.c = nullptr; // reads see the register as written here
        io.r.param = nullptr;
    };
    take(kTwcr, &TwiBus::onControl);
    take(kTwsr, &TwiBus::onStatusWrite);
    take(kTwdr, &TwiBus::onData);
    setStatus(kNoState);
}

void TwiBus::onControl(avr_t *, avr_io_addr_t, std::uint8_t value, void *param)
{
    static_cast<TwiBus *>(param)->control(value);
}

void TwiBus::onStatusWrite(avr_t *avr, avr_io_addr_t, std::uint8_t value, void *)
{
    // Only the prescaler bits are writable.
    avr->data[kTwsr] = static_cast<std::uint8_t>((avr->data[kTwsr] & ~kPrescalerBits) | (value & kPrescalerBits));
}

void TwiBus::onData(avr_t *avr, avr_io_addr_t, std::uint8_t value, void *)
{
    avr->data[kTwdr] = value;
}

void TwiBus::setStatus(std::uint8_t status)
{
    m_avr->data[kTwsr] = static_cast<std::uint8_t>(status | (m_avr->data[kTwsr] & kPrescalerBits));
}

void TwiBus::control(std::uint8_t value)
{
    std::uint8_t &twcr = m_avr->data[kTwcr];
    const bool go = value & kTwint; // writing one clears TWINT and starts a step
    twcr = static_cast<std::uint8_t>((value & ~kTwint) | (go ? 0 : twcr & kTwint));
    if (!(value & kTwen)) {
        avr_cycle_timer_cancel(m_avr, &TwiBus::onStepDone, this);
        m_phase = Phase::Idle;
        setStatus(kNoState);
        return;
    }
    if (!go)
        return;
    if ((value & kTwsto) && !(value & kTwsta)) {
        m_device.stop();
        m_phase = Phase::Idle;
        twcr = static_cast<std::uint8_t>(twcr & ~kTwsto); // done at once; TWINT stays clear
        setStatus(kNoState);
        return;
    }
    if (value & kTwsta) {
        m_log.twiStart(static_cast<double>(m_avr->cycle) * 1e6 / m_avr->frequency);
        if (m_device.holdsSda())
            return; // the bus never becomes free: the START waits for ever
        begin(m_phase == Phase::Idle ? kStart : kRepeatedStart, 1, Phase::Started);
        return;
    }
    switch (m_phase) {
    case Phase::Started: {
        const std::uint8_t sla = m_avr->data[kTwdr];
        const bool ack = m_device.address(sla);
        if (sla & 1)
            begin(ack ? kSlaRAck : kSlaRNack, 9, ack ? Phase::Receiving : Phase::Refused);
        else
            begin(ack ? kSlaWAck : kSlaWNack, 9, ack ? Phase::Transmitting : Phase::Refused);
        return;
    }
    case Phase::Transmitting: {
        const bool ack = m_device.write(m_avr->data[kTwdr]);
        begin(ack ? kDataAck : kDataNack, 9, ack ? Phase::Transmitting : Phase::Refused);
        return;
    }
    case Phase::Receiving:
        m_received = m_device.read();
        m_receiving = true;
        begin((value & kTwea) ? kReadAck : kReadNack, 9,
              (value & kTwea) ? Phase::Receiving : Phase::Refused);
        return;
    case Phase::Idle:
    case Phase::Refused:
        return; // only START or STOP mean anything now
    }
}

void TwiBus::begin(std::uint8_t status, int sclPeriods, Phase next)
{
    const unsigned prescale = 1u << (2 * (m_avr->data[kTwsr] & kPrescalerBits));
    const avr_cycle_count_t sclCycles = 16 + 2ull * m_avr->data[kTwbr] * prescale;
    m_nextStatus = status;
    m_nextPhase = next;
    avr_cycle_timer_register(m_avr, sclCycles * static_cast<avr_cycle_count_t>(sclPeriods), &TwiBus::onStepDone, this);
}

avr_cycle_count_t TwiBus::onStepDone(avr_t *avr, avr_cycle_count_t, void *param)
{
    auto &self = *static_cast<TwiBus *>(param);
    self.m_phase = self.m_nextPhase;
    if (std::exchange(self.m_receiving, false))
        avr->data[kTwdr] = self.m_received;
    self.setStatus(self.m_nextStatus);
    avr->data[kTwcr] = static_cast<std::uint8_t>(avr->data[kTwcr] | kTwint);
    return 0;
}

} // namespace sim
