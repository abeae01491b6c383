#pragma once
// A host fw::Platform for the controller tests: a manual clock, decoded replies, the last
// pulse per servo, an IMU sample and a byte array as EEPROM (blank = 0xFF).

#include "logic/platform.h"
#include "protocol/framedecoder.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace spoonbot::test {

struct Reply
{
    uint8_t type = 0;
    uint8_t seq = 0;
    std::vector<uint8_t> body;
};

class FakePlatform final : public fw::Platform
{
public:
    FakePlatform() { m_storage.fill(0xFF); }

    uint32_t millisNow() override { return nowMs; }
    uint32_t lastByteMillis() override { return nowMs - byteAgeMs; }
    bool send(const uint8_t *data, uint16_t length) override
    {
        if (length > sendSpace()) {
            ++refusedSends;
            return false;
        }
        for (uint16_t i = 0; i < length; ++i) {
            wire.push_back(data[i]);
            if (m_decoder.feed(data[i]) == proto::FrameDecoder::Result::FrameReady) {
                const proto::Frame &f = m_decoder.frame();
                replies.push_back({f.type, f.seq, std::vector<uint8_t>(f.body, f.body + f.bodyLength)});
            }
        }
        return true;
    }
    uint16_t sendSpace() override { return txSpace; }
    uint16_t receiveCapacity() override { return 255; }
    void setServoPulse(uint8_t joint, uint16_t halfMicros) override
    {
        if (held)
            emitted = false; // as the board: a width set during a hold never reaches a servo
        else
            pulses.at(joint) = halfMicros;
    }
    void holdPulses() override { held = true; }
    void releasePulses() override
    {
        held = false;
        emitted = true;
    }
    bool pulsesHeld() override { return held; }
    bool lastPulsesEmitted() override { return emitted; }
    bool stopButtonPressed() override { return buttonPressed; }
    bool imuAccel(int16_t accelMg[3]) override
    {
        std::memcpy(accelMg, accel.data(), sizeof(int16_t) * 3);
        return imuOk;
    }
    void readSettings(uint16_t address, uint8_t *data, uint16_t length) override
    {
        std::memcpy(data, m_storage.data() + address, length);
    }
    void writeSettings(uint16_t address, const uint8_t *data, uint16_t length) override
    {
        ++settingsWrites;
        std::memcpy(m_storage.data() + address, data, length);
    }

    uint8_t *storage() { return m_storage.data(); }

    uint32_t nowMs = 0;                 //!< [ms]
    uint32_t byteAgeMs = 0;             //!< [ms] how long ago the newest byte arrived
    uint16_t txSpace = 1024;            //!< [bytes]
    std::vector<uint8_t> wire;          //!< every byte sent
    std::vector<Reply> replies;         //!< every valid frame sent
    std::array<uint16_t, 5> pulses{};   //!< [0.5 us ticks] last pulse per servo
    std::array<int16_t, 3> accel{{12, -34, 1000}}; //!< [mg]
    bool imuOk = true;
    int settingsWrites = 0;
    int refusedSends = 0;               //!< send() calls that did not fit
    bool held = false;                  //!< a hold is in force
    bool emitted = true;                //!< the last widths set reached the servos
    bool buttonPressed = false;

private:
    std::array<uint8_t, 4096> m_storage{};
    proto::FrameDecoder m_decoder;
};

} // namespace spoonbot::test
