#pragma once
// The board under the simulated robot: fw::Platform on the host, with the Mega's buffer
// sizes, an EEPROM that keeps its contents across resets, the servo pulses the controller
// sets and the IMU sample the robot synthesizes. No Qt.

#include "logic/platform.h"

#include <array>
#include <cstdint>
#include <deque>

namespace spoonbot::sim {

class SimPlatform final : public fw::Platform
{
public:
    static constexpr std::uint16_t kRxCapacityBytes = 255; //!< [bytes] as the Mega's ring
    static constexpr std::uint16_t kTxBufferBytes = 256;   //!< [bytes]
    static constexpr std::uint16_t kEepromBytes = 4096;    //!< [bytes] ATmega2560
    static constexpr std::uint32_t kStopButtonReleaseMs = 50; //!< [ms] debounce, as the board

    std::uint32_t millisNow() override { return m_nowMs; }
    //! The simulated robot hands each byte over in the millisecond it arrives.
    std::uint32_t lastByteMillis() override { return m_nowMs; }
    bool send(const std::uint8_t *data, std::uint16_t length) override;
    std::uint16_t sendSpace() override;
    std::uint16_t receiveCapacity() override { return kRxCapacityBytes; }
    void setServoPulse(std::uint8_t joint, std::uint16_t halfMicros) override;
    void holdPulses() override { m_held = true; }
    void releasePulses() override;
    bool pulsesHeld() override { return m_held; }
    //! Pulses take effect at once here, so only a width set during a hold is dropped.
    bool lastPulsesEmitted() override { return !m_dropped; }
    bool stopButtonPressed() override;
    bool imuAccel(std::int16_t accelMg[3]) override;
    void readSettings(std::uint16_t address, std::uint8_t *data, std::uint16_t length) override;
    void writeSettings(std::uint16_t address, const std::uint8_t *data, std::uint16_t length) override;

    // The simulated board's side.
    //! What a reset does to the board: pulses off, no hold unless the button is pressed.
    void reset();
    void setNowMs(std::uint32_t nowMs) { m_nowMs = nowMs; }
    //! Presses (true) or releases the wired STOP button; pressing holds at once, as the
    //! board's interrupt does.
    void setStopButton(bool pressed);
    void setImu(bool present, const std::array<std::int16_t, 3> &accelMg);
    //! Takes up to `maxBytes` queued transmit bytes.
    std::deque<std::uint8_t> takeTx(std::size_t maxBytes);
    void clearTx() { m_tx.clear(); }
    std::uint16_t pulseHalfUs(int joint) const { return m_pulseHalfUs[static_cast<std::size_t>(joint)]; }

private:
    std::uint32_t m_nowMs = 0; //!< [ms]
    std::deque<std::uint8_t> m_tx;
    std::array<std::uint16_t, 5> m_pulseHalfUs{}; //!< [0.5 us], 0 = no pulse
    bool m_held = false;
    bool m_dropped = false;            //!< a width was set during the hold
    bool m_buttonDown = false;
    std::uint32_t m_buttonUpMs = 0;    //!< [ms] when the button was last released
    bool m_imuPresent = true;
    std::array<std::int16_t, 3> m_accelMg{}; //!< [mg]
    std::array<std::uint8_t, kEepromBytes> m_eeprom = blankEeprom();

    static std::array<std::uint8_t, kEepromBytes> blankEeprom();
};

} // namespace spoonbot::sim
