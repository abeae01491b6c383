#include "logic/controller.h"

#include "logic/safety.h"
#include "logic/servo.h"

namespace fw {

Controller::Controller(Platform &platform) : m_platform(platform)
{
    settings_defaults(m_settings);
}

void Controller::begin()
{
    const bool stored = settings_load(m_platform, m_settings);
    m_configuredMask = stored ? static_cast<uint8_t>((1u << proto::kJointCount) - 1) : 0;
    m_settingsCrc = settings_crc(m_settings);
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        m_platform.setServoPulse(j, 0);
    const uint8_t resync = proto::kDelimiter; // ends whatever the bootloader left behind
    m_platform.send(&resync, 1);
    sendHello(m_txSeq++);
}

void Controller::receive(uint8_t byte)
{
    const proto::FrameDecoder::Result result = m_decoder.feed(byte);
    if (result == proto::FrameDecoder::Result::Pending)
        return;
    // A damaged frame's type and seq cannot be trusted: NAK it anonymously.
    if (!m_decoder.intact())
        return sendNak(0, 0, m_decoder.error());
    const proto::Frame &frame = m_decoder.frame();
    // Any intact host frame proves the host alive, even one NAKed; an echo of our own
    // frames (a looped-back line) must not.
    if (proto::isHostType(frame.type)) {
        m_heardHost = true;
        m_lastFrameMs = m_platform.lastByteMillis();
    }
    // STOP is never refused: an intact one stops whatever its body (counted, not NAKed).
    if (result == proto::FrameDecoder::Result::Error && frame.type != static_cast<uint8_t>(proto::MsgType::Stop))
        return sendNak(frame.type, frame.seq, m_decoder.error());
    handleFrame(frame);
}

void Controller::servoTick()
{
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        m_previousCdeg[j] = m_commandedCdeg[j];
    m_previousPowered = m_powered;
    checkHolds(m_platform.millisNow());
    if (m_state == proto::State::Running) {
        int16_t targetCdeg[proto::kJointCount];
        if (m_player.pop(targetCdeg)) {
            m_starved = false;
            playSetpoint(targetCdeg);
        } else if (!m_starved) {
            m_starved = true;
            ++m_underruns;
        }
    }
    outputPulses();
    if (--m_ticksToStatus == 0) {
        m_ticksToStatus = proto::kStatusIntervalTicks;
        m_statusDue = true;
    }
}

void Controller::poll()
{
    const uint32_t nowMs = m_platform.millisNow();
    checkHolds(nowMs);
    if (m_statusDue) {
        m_statusDue = false;
        if (connected(nowMs))
            sendMessage(status(), m_txSeq++);
    }
}

proto::Status Controller::status()
{
    proto::Status s;
    s.state = m_state;
    int16_t accelMg[3] = {0, 0, 0};
    const bool imuOk = m_platform.imuAccel(accelMg);
    s.flags = static_cast<uint8_t>((allConfigured() ? proto::kFlagConfigured : 0)
                                   | (imuOk ? proto::kFlagImuOk : 0)
                                   | (m_starved ? proto::kFlagStarved : 0)
                                   | (m_powered ? proto::kFlagServosPowered : 0)
                                   | (m_state == proto::State::Stopped ? proto::kFlagStopLatched : 0)
                                   | (m_platform.stopButtonPressed() ? proto::kFlagStopButton : 0));
    s.fault = m_fault;
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        s.commandedCdeg[j] = m_commandedCdeg[j];
    for (uint8_t i = 0; i < 3; ++i)
        s.accelMg[i] = imuOk ? accelMg[i] : 0;
    s.bufferFill = m_player.fill();
    s.freeSetpoints = m_player.freeSpace();
    s.lastApplied = m_player.lastApplied();
    s.nextSeq = m_player.nextSeq();
    s.underruns = m_underruns;
    s.clamped = m_clamped;
    s.rateLimited = m_rateLimited;
    s.rxCrcErrors = m_decoder.crcErrors();
    s.rxFramingErrors = m_decoder.framingErrors();
    s.rxOverlong = m_decoder.overlongErrors();
    s.rxMessageErrors = m_decoder.messageErrors();
    s.txDropped = m_txDropped;
    s.uptimeMs = m_platform.millisNow();
    return s;
}

bool Controller::allConfigured() const
{
    return m_configuredMask == (1u << proto::kJointCount) - 1;
}

bool Controller::connected(uint32_t nowMs) const
{
    return m_heardHost && nowMs - m_lastFrameMs < proto::kLinkTimeoutMs;
}

void Controller::checkHostSilence(uint32_t nowMs)
{
    if (m_state == proto::State::Running && nowMs - m_lastFrameMs >= proto::kHostTimeoutMs) {
        m_state = proto::State::Fault;
        m_fault = proto::Code::HostSilent;
        flush();
        holdServos();
    }
}

void Controller::checkHolds(uint32_t nowMs)
{
    checkHostSilence(nowMs);
    // The button's interrupt has held already; this is the poll behind it.
    if (m_platform.stopButtonPressed())
        m_platform.holdPulses();
    if (m_platform.pulsesHeld() && !m_holding)
        followHold();
}

void Controller::holdServos()
{
    m_platform.holdPulses();
    if (!m_holding)
        followHold();
}

void Controller::followHold()
{
    m_holding = true;
    if (!m_platform.lastPulsesEmitted()) {
        for (uint8_t j = 0; j < proto::kJointCount; ++j)
            m_commandedCdeg[j] = m_previousCdeg[j];
        m_powered = m_previousPowered;
    }
    if (m_state != proto::State::Stopped && m_state != proto::State::Fault) {
        m_state = proto::State::Stopped;
        flush();
    }
}

void Controller::playSetpoint(const int16_t targetCdeg[proto::kJointCount])
{
    bool clamped = false;
    bool limited = false;
    for (uint8_t j = 0; j < proto::kJointCount; ++j) {
        const proto::JointConfig &config = m_settings.joints[j];
        const int16_t target = safety_clampAngle(config, targetCdeg[j], clamped);
        // An unpowered servo's position is unknown: the first setpoint is taken as is.
        m_commandedCdeg[j] = m_powered ? safety_step(config, m_commandedCdeg[j], target, limited)
                                       : target;
    }
    m_powered = true;
    m_clamped = static_cast<uint16_t>(m_clamped + (clamped ? 1 : 0));
    m_rateLimited = static_cast<uint16_t>(m_rateLimited + (limited ? 1 : 0));
}

void Controller::outputPulses()
{
    if (!m_powered)
        return;
    for (uint8_t j = 0; j < proto::kJointCount; ++j)
        m_platform.setServoPulse(j, servo_pulseHalfUs(m_settings.joints[j], m_commandedCdeg[j]));
}

void Controller::flush()
{
    m_player.clear();
    m_starved = false;
}

} // namespace fw
