// Protocol handling: one handler per host message (PROTOCOL.md). Each validates the whole
// frame against the state first, then acts, and sends exactly one reply.

#include "logic/controller.h"
#include "logic/servo.h"

namespace fw {

using proto::Code;
using proto::MsgType;
using proto::State;

void Controller::handleFrame(const proto::Frame &frame)
{
    switch (static_cast<MsgType>(frame.type)) {
    case MsgType::HelloRequest: sendHello(frame.seq); break;
    case MsgType::Config: handleConfig(frame); break;
    case MsgType::Setpoints: handleSetpoints(frame); break;
    case MsgType::Start: handleStart(frame.seq); break;
    case MsgType::Pause: handlePause(frame.seq); break;
    case MsgType::Resume: handleResume(frame.seq); break;
    case MsgType::Stop: handleStop(frame.seq); break;
    case MsgType::Clear: handleClear(frame.seq); break;
    case MsgType::Heartbeat: sendAck(frame.type, frame.seq); break;
    default: sendNak(frame.type, frame.seq, Code::UnknownType); break; // firmware→host types
    }
}

bool Controller::rejectLatched(const proto::Frame &frame)
{
    if (m_state == State::Stopped)
        sendNak(frame.type, frame.seq, Code::Stopped);
    else if (m_state == State::Fault)
        sendNak(frame.type, frame.seq, Code::Faulted);
    else
        return false;
    return true;
}

void Controller::handleConfig(const proto::Frame &frame)
{
    if (rejectLatched(frame))
        return;
    proto::Config message;
    message.unpack(frame.body, frame.bodyLength); // length checked by the decoder
    if (m_state != State::Idle)
        return sendNak(frame.type, frame.seq, Code::Busy, message.joint);
    if (message.joint >= proto::kJointCount)
        return sendNak(frame.type, frame.seq, Code::ConfigJoint, message.joint);
    const Code check = proto::checkJointConfig(message.config);
    if (check != Code::Ok)
        return sendNak(frame.type, frame.seq, check, message.joint);
    // A held servo must not jump, nor be left outside its limits: a new calibration may not
    // change its pulse or exclude its angle.
    const int16_t heldCdeg = m_commandedCdeg[message.joint];
    if (m_powered
        && (servo_pulseHalfUs(message.config, heldCdeg)
                != servo_pulseHalfUs(m_settings.joints[message.joint], heldCdeg)
            || heldCdeg < message.config.minAngleCdeg || heldCdeg > message.config.maxAngleCdeg))
        return sendNak(frame.type, frame.seq, Code::Busy, message.joint);

    const bool changed = !(m_settings.joints[message.joint] == message.config);
    m_settings.joints[message.joint] = message.config;
    m_configuredMask = static_cast<uint8_t>(m_configuredMask | (1u << message.joint));
    // Only a complete set is stored, and only when it changed (EEPROM writes are slow).
    if (allConfigured() && changed)
        settings_store(m_platform, m_settings);
    m_settingsCrc = settings_crc(m_settings);

    proto::ConfigAck ack;
    ack.joint = message.joint;
    ack.configuredMask = m_configuredMask;
    ack.settingsCrc = m_settingsCrc;
    sendMessage(ack, frame.seq);
}

void Controller::handleSetpoints(const proto::Frame &frame)
{
    if (rejectLatched(frame))
        return;
    proto::Setpoints batch;
    batch.unpack(frame.body, frame.bodyLength);
    const Code accepted = m_player.accept(batch);
    if (accepted != Code::Ok)
        return sendNak(frame.type, frame.seq, accepted);
    sendAck(frame.type, frame.seq);
}

void Controller::handleStart(uint8_t seq)
{
    const uint8_t type = static_cast<uint8_t>(MsgType::Start);
    if (m_state == State::Stopped)
        return sendNak(type, seq, Code::Stopped);
    if (m_state == State::Fault)
        return sendNak(type, seq, Code::Faulted);
    if (!allConfigured())
        return sendNak(type, seq, Code::NotConfigured);
    if (m_state != State::Idle)
        return sendNak(type, seq, Code::BadState);
    if (m_player.fill() == 0)
        return sendNak(type, seq, Code::BufferEmpty);
    m_state = State::Running;
    m_starved = false;
    sendAck(type, seq);
}

void Controller::handlePause(uint8_t seq)
{
    const uint8_t type = static_cast<uint8_t>(MsgType::Pause);
    if (m_state != State::Running)
        return sendNak(type, seq, m_state == State::Stopped ? Code::Stopped
                                  : m_state == State::Fault ? Code::Faulted : Code::BadState);
    m_state = State::Paused;
    m_starved = false;
    sendAck(type, seq);
}

void Controller::handleResume(uint8_t seq)
{
    const uint8_t type = static_cast<uint8_t>(MsgType::Resume);
    if (m_state != State::Paused)
        return sendNak(type, seq, m_state == State::Stopped ? Code::Stopped
                                  : m_state == State::Fault ? Code::Faulted : Code::BadState);
    m_state = State::Running;
    sendAck(type, seq);
}

void Controller::handleStop(uint8_t seq)
{
    m_state = State::Stopped;
    flush();
    holdServos();
    sendAck(static_cast<uint8_t>(MsgType::Stop), seq);
}

void Controller::handleClear(uint8_t seq)
{
    const uint8_t type = static_cast<uint8_t>(MsgType::Clear);
    if (m_state == State::Running)
        return sendNak(type, seq, Code::BadState);
    if (m_platform.stopButtonPressed())
        return sendNak(type, seq, Code::StopButton);
    m_state = State::Idle;
    m_fault = Code::Ok;
    flush();
    m_platform.releasePulses();
    m_holding = false;
    sendAck(type, seq);
}

void Controller::sendAck(uint8_t type, uint8_t seq)
{
    proto::Ack ack;
    ack.ackedType = type;
    ack.state = m_state;
    ack.freeSetpoints = m_player.freeSpace();
    ack.nextSeq = m_player.nextSeq();
    sendMessage(ack, seq);
}

void Controller::sendNak(uint8_t type, uint8_t seq, Code error, uint8_t joint)
{
    proto::Nak nak;
    nak.rejectedType = type;
    nak.error = error;
    nak.joint = joint;
    nak.state = m_state;
    nak.freeSetpoints = m_player.freeSpace();
    nak.nextSeq = m_player.nextSeq();
    sendMessage(nak, seq);
}

void Controller::sendHello(uint8_t seq)
{
    proto::Hello hello;
    hello.firmwareMajor = kFirmwareVersionMajor;
    hello.firmwareMinor = kFirmwareVersionMinor;
    hello.firmwarePatch = kFirmwareVersionPatch;
    hello.bufferSetpoints = Player::kCapacity;
    hello.bufferBytes = m_platform.receiveCapacity();
    hello.configuredMask = m_configuredMask;
    hello.settingsCrc = m_settingsCrc;
    sendMessage(hello, seq);
}

} // namespace fw
