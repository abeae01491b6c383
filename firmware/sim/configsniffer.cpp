#include "configsniffer.h"

#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_io.h>
#include <sim_irq.h>

#include <cstdio>

namespace sim {

bool ConfigSniffer::attach(char uartName)
{
    avr_irq_t *input = avr_io_getirq(m_avr, AVR_IOCTL_UART_GETIRQ(uartName), UART_IRQ_INPUT);
    if (!input) {
        std::fprintf(stderr, "spoonbot-sim: no UART%c input IRQ\n", uartName);
        return false;
    }
    avr_irq_register_notify(input, &ConfigSniffer::onByte, this);
    return true;
}

void ConfigSniffer::onByte(avr_irq_t *, std::uint32_t value, void *param)
{
    auto &self = *static_cast<ConfigSniffer *>(param);
    if (self.m_decoder.feed(static_cast<std::uint8_t>(value)) != proto::FrameDecoder::Result::FrameReady)
        return;
    const proto::Frame &frame = self.m_decoder.frame();
    proto::Config config;
    if (frame.type != static_cast<std::uint8_t>(proto::MsgType::Config)
        || !config.unpack(frame.body, frame.bodyLength) || config.joint >= proto::kJointCount)
        return;
    self.m_configs[config.joint] = config.config;
}

} // namespace sim
