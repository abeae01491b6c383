#pragma once
// The portable controller: decodes host frames, plays setpoints one per servo tick
// through the safety limits, and reports STATUS. The same code runs on the Arduino
// (firmware/avr) and in the host's simulated robot. No heap, no STL (avr-g++ gnu++14).

#include "logic/platform.h"
#include "logic/player.h"
#include "logic/settings.h"
#include "protocol/framedecoder.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <stdint.h>

namespace fw {

const uint8_t kFirmwareVersionMajor = 0;
const uint8_t kFirmwareVersionMinor = 2;
const uint8_t kFirmwareVersionPatch = 0;

class Controller
{
public:
    explicit Controller(Platform &platform);

    //! Loads settings, turns the pulses off and sends HELLO. No motion until every joint
    //! is configured and the host sent START.
    void begin();
    //! Feeds one byte from the host.
    void receive(uint8_t byte);
    //! Exactly once per 20 ms servo period, from the main loop.
    void servoTick();
    //! Housekeeping between ticks (cheap): host-silence check, due STATUS.
    void poll();

    proto::State state() const { return m_state; }
    proto::Code fault() const { return m_fault; }
    uint8_t configuredMask() const { return m_configuredMask; } //!< bit j = joint j
    bool servosPowered() const { return m_powered; }
    const proto::JointConfig &jointConfig(uint8_t joint) const { return m_settings.joints[joint]; }
    //! Commanded angle of `joint` after the limits [0.01 deg].
    int16_t commandedCdeg(uint8_t joint) const { return m_commandedCdeg[joint]; }
    //! The STATUS the controller would send now.
    proto::Status status();

private:
    // hostcommands.cpp: one handler per host message; each sends exactly one reply.
    void handleFrame(const proto::Frame &frame);
    void handleConfig(const proto::Frame &frame);
    void handleSetpoints(const proto::Frame &frame);
    void handleStart(uint8_t seq);
    void handlePause(uint8_t seq);
    void handleResume(uint8_t seq);
    void handleStop(uint8_t seq);
    void handleClear(uint8_t seq);
    //! NAK Stopped/Faulted when a latch blocks `type`; true if it did.
    bool rejectLatched(const proto::Frame &frame);
    void sendAck(uint8_t type, uint8_t seq);
    void sendNak(uint8_t type, uint8_t seq, proto::Code error, uint8_t joint = proto::kNoJoint);
    void sendHello(uint8_t seq);

    // controller.cpp
    bool allConfigured() const;
    bool connected(uint32_t nowMs) const;
    void checkHostSilence(uint32_t nowMs);
    //! Host silence, the STOP button and a hold the board latched by itself, at every
    //! tick and poll.
    void checkHolds(uint32_t nowMs);
    //! Holds the servos now (STOP, fault) and follows the hold.
    void holdServos();
    //! The servos are held, by the controller or the board: commanded angles become the
    //! emitted ones again, and any state but FAULT becomes STOPPED.
    void followHold();
    void playSetpoint(const int16_t targetCdeg[proto::kJointCount]);
    void outputPulses();
    void flush();

    template <typename Message>
    void sendMessage(const Message &message, uint8_t seq)
    {
        const uint16_t length = proto::encodeMessage(message, seq, m_tx, sizeof m_tx);
        if (length == 0 || !m_platform.send(m_tx, length))
            ++m_txDropped;
    }

    Platform &m_platform;
    proto::FrameDecoder m_decoder;
    Player m_player;
    settings_t m_settings;
    uint16_t m_settingsCrc = 0;
    uint8_t m_configuredMask = 0;     //!< bit j = joint j configured
    proto::State m_state = proto::State::Idle;
    proto::Code m_fault = proto::Code::Ok;
    int16_t m_commandedCdeg[proto::kJointCount] = {}; //!< [0.01 deg]
    bool m_powered = false;           //!< pulses on (after the first played setpoint)
    //! Commanded angles and power before this tick's setpoint: what the servos keep if a
    //! hold drops the setpoint's widths before they are emitted [0.01 deg].
    int16_t m_previousCdeg[proto::kJointCount] = {};
    bool m_previousPowered = false;
    bool m_holding = false;           //!< the hold in force is followed; ends with CLEAR
    bool m_starved = false;           //!< RUNNING with an empty buffer: holding
    bool m_heardHost = false;         //!< an intact host frame arrived since begin()
    uint32_t m_lastFrameMs = 0;       //!< [ms] arrival of the last intact host frame
    uint8_t m_ticksToStatus = proto::kStatusIntervalTicks;
    bool m_statusDue = false;
    uint8_t m_txSeq = 0;              //!< counter of unsolicited frames
    uint16_t m_underruns = 0;
    uint16_t m_clamped = 0;
    uint16_t m_rateLimited = 0;
    uint16_t m_txDropped = 0;
    uint8_t m_tx[proto::kMaxWireFrameBytes] = {};
};

} // namespace fw
