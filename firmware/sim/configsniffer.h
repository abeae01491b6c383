#pragma once
// Listens to what the host sends on UART0 and keeps the last CONFIG each joint got, so
// the emulated arm turns pulses back into the angles the firmware meant (the same
// calibration, whoever configured it: the robot link or a test).

#include "protocol/framedecoder.h"
#include "protocol/messages.h"

#include <array>
#include <cstdint>
#include <optional>

struct avr_t;
struct avr_irq_t;

namespace sim {

class ConfigSniffer
{
public:
    explicit ConfigSniffer(avr_t *avr) : m_avr(avr) {}

    //! Hooks UART `uartName`'s input; false (message on stderr) on failure.
    bool attach(char uartName);

    //! The calibration of `joint` [0, 5), empty before its first CONFIG.
    const std::optional<proto::JointConfig> &config(int joint) const { return m_configs[joint]; }

private:
    static void onByte(avr_irq_t *irq, std::uint32_t value, void *param);

    avr_t *m_avr = nullptr;
    proto::FrameDecoder m_decoder;
    std::array<std::optional<proto::JointConfig>, proto::kJointCount> m_configs{};
};

} // namespace sim
