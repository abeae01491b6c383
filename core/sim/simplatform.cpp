#include "sim/simplatform.h"

#include <algorithm>

namespace spoonbot::sim {

bool SimPlatform::send(const std::uint8_t *data, std::uint16_t length)
{
    if (length > sendSpace())
        return false;
    m_tx.insert(m_tx.end(), data, data + length);
    return true;
}

std::uint16_t SimPlatform::sendSpace()
{
    return static_cast<std::uint16_t>(kTxBufferBytes - m_tx.size());
}

void SimPlatform::setServoPulse(std::uint8_t joint, std::uint16_t halfMicros)
{
    if (joint >= m_pulseHalfUs.size())
        return;
    if (m_held)
        m_dropped = m_dropped || m_pulseHalfUs[joint] != halfMicros;
    else
        m_pulseHalfUs[joint] = halfMicros;
}

void SimPlatform::reset()
{
    m_pulseHalfUs.fill(0);
    m_held = m_buttonDown;
    m_dropped = false;
}

void SimPlatform::releasePulses()
{
    m_held = false;
    m_dropped = false;
}

bool SimPlatform::stopButtonPressed()
{
    return m_buttonDown || (m_buttonUpMs != 0 && m_nowMs - m_buttonUpMs < kStopButtonReleaseMs);
}

void SimPlatform::setStopButton(bool pressed)
{
    if (pressed)
        m_held = true;
    else if (m_buttonDown)
        m_buttonUpMs = m_nowMs;
    m_buttonDown = pressed;
}

bool SimPlatform::imuAccel(std::int16_t accelMg[3])
{
    if (!m_imuPresent)
        return false;
    std::copy(m_accelMg.begin(), m_accelMg.end(), accelMg);
    return true;
}

void SimPlatform::readSettings(std::uint16_t address, std::uint8_t *data, std::uint16_t length)
{
    for (std::uint16_t i = 0; i < length; ++i) {
        const std::size_t at = static_cast<std::size_t>(address) + i;
        data[i] = at < m_eeprom.size() ? m_eeprom[at] : 0xFF;
    }
}

void SimPlatform::writeSettings(std::uint16_t address, const std::uint8_t *data, std::uint16_t length)
{
    for (std::uint16_t i = 0; i < length; ++i) {
        const std::size_t at = static_cast<std::size_t>(address) + i;
        if (at < m_eeprom.size())
            m_eeprom[at] = data[i];
    }
}

void SimPlatform::setImu(bool present, const std::array<std::int16_t, 3> &accelMg)
{
    m_imuPresent = present;
    m_accelMg = accelMg;
}

std::deque<std::uint8_t> SimPlatform::takeTx(std::size_t maxBytes)
{
    const auto count = static_cast<std::ptrdiff_t>(std::min(maxBytes, m_tx.size()));
    std::deque<std::uint8_t> taken(m_tx.begin(), m_tx.begin() + count);
    m_tx.erase(m_tx.begin(), m_tx.begin() + count);
    return taken;
}

std::array<std::uint8_t, SimPlatform::kEepromBytes> SimPlatform::blankEeprom()
{
    std::array<std::uint8_t, kEepromBytes> eeprom{};
    eeprom.fill(0xFF);
    return eeprom;
}

} // namespace spoonbot::sim
