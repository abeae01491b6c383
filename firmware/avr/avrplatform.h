#pragma once
// fw::Platform on the Arduino Mega 2560: forwards to the board modules.

#include "logic/platform.h"

namespace board {

class AvrPlatform final : public fw::Platform
{
public:
    uint32_t millisNow() override;
    uint32_t lastByteMillis() override;
    bool send(const uint8_t *data, uint16_t length) override;
    uint16_t sendSpace() override;
    uint16_t receiveCapacity() override;
    void setServoPulse(uint8_t joint, uint16_t halfMicros) override;
    void holdPulses() override;
    void releasePulses() override;
    bool pulsesHeld() override;
    bool lastPulsesEmitted() override;
    bool stopButtonPressed() override;
    bool imuAccel(int16_t accelMg[3]) override;
    void readSettings(uint16_t address, uint8_t *data, uint16_t length) override;
    void writeSettings(uint16_t address, const uint8_t *data, uint16_t length) override;
};

} // namespace board
