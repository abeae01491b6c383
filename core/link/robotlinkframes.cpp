// RobotLink: sending frames, matching replies, handling lost frames and STATUS.

#include "link/fixedpoint.h"
#include "link/linkconstants.h"
#include "link/robotlink.h"
#include "protocol/frameencoder.h"

namespace spoonbot::link {

namespace {

//! The firmware state a command leads to; a NAK that finds the firmware there already
//! (a resent command whose first reply was lost) is a success.
std::optional<proto::State> goalOf(proto::MsgType type)
{
    switch (type) {
    case proto::MsgType::Start: return proto::State::Running;
    case proto::MsgType::Pause: return proto::State::Paused;
    case proto::MsgType::Resume: return proto::State::Running;
    case proto::MsgType::Stop: return proto::State::Stopped;
    case proto::MsgType::Clear: return proto::State::Idle;
    default: return std::nullopt;
    }
}

QString typeName(proto::MsgType type)
{
    switch (type) {
    case proto::MsgType::Start: return QStringLiteral("START");
    case proto::MsgType::Pause: return QStringLiteral("PAUSE");
    case proto::MsgType::Resume: return QStringLiteral("RESUME");
    case proto::MsgType::Stop: return QStringLiteral("STOP");
    case proto::MsgType::Clear: return QStringLiteral("CLEAR");
    case proto::MsgType::Config: return QStringLiteral("CONFIG");
    case proto::MsgType::Setpoints: return QStringLiteral("SETPOINTS");
    default: return QStringLiteral("frame 0x%1").arg(static_cast<int>(type), 2, 16, QLatin1Char('0'));
    }
}

} // namespace

QByteArray RobotLink::encodeNextFrame(proto::MsgType type, const std::uint8_t *body, std::uint8_t length) const
{
    std::uint8_t wire[proto::kMaxWireFrameBytes];
    const std::uint16_t wireBytes = proto::encodeFrame(type, m_txSeq, body, length, wire, sizeof wire);
    return QByteArray(reinterpret_cast<const char *>(wire), wireBytes);
}

std::uint16_t RobotLink::sendFrame(proto::MsgType type, const std::uint8_t *body, std::uint8_t length,
                                   InFlightFrame record)
{
    return sendEncoded(type, encodeNextFrame(type, body, length), record);
}

std::uint16_t RobotLink::sendEncoded(proto::MsgType type, const QByteArray &wire, InFlightFrame record)
{
    const auto wireBytes = static_cast<std::uint16_t>(wire.size());
    record.seq = m_txSeq++;
    record.type = type;
    record.wireBytes = wireBytes;
    record.sentMs = m_lastSentMs = nowMs();
    m_window.add(record);
    m_peakInFlightBytes = std::max<int>(m_peakInFlightBytes, m_window.bytes());
    m_transport->write(wire);
    return wireBytes;
}

void RobotLink::sendCommand(proto::MsgType type, int attempt)
{
    if (!m_transport)
        return;
    // Heartbeats matter only when nothing else is in flight; they never overrun the window.
    if (type == proto::MsgType::Heartbeat && !m_window.fits(proto::maxWireBytes(0), 0))
        return;
    if (goalOf(type))
        m_lastStateCommand = type;
    InFlightFrame record;
    record.attempt = attempt;
    sendFrame(type, nullptr, 0, record);
}

void RobotLink::onReply(const proto::Frame &frame)
{
    proto::State firmware = proto::State::Idle;
    proto::Code error = proto::Code::Ok;
    std::uint8_t free = 0;
    std::uint16_t nextSeq = 0;
    std::optional<InFlightFrame> answered;
    std::vector<InFlightFrame> lost;
    if (frame.type == static_cast<std::uint8_t>(proto::MsgType::Ack)) {
        proto::Ack ack;
        if (!ack.unpack(frame.body, frame.bodyLength))
            return;
        firmware = ack.state;
        free = ack.freeSetpoints;
        nextSeq = ack.nextSeq;
        answered = m_window.answer(frame.seq, lost);
    } else {
        proto::Nak nak;
        if (!nak.unpack(frame.body, frame.bodyLength))
            return;
        ++m_counters.naks;
        firmware = nak.state;
        error = nak.error;
        free = nak.freeSetpoints;
        nextSeq = nak.nextSeq;
        if (nak.rejectedType == 0) {
            // A damaged frame is NAKed anonymously; replies come in order, so it is the
            // oldest one in flight, and it is as good as lost.
            if (const auto damaged = m_window.answerOldest())
                lost.push_back(*damaged);
        } else {
            answered = m_window.answer(frame.seq, lost);
        }
    }
    m_window.setFreeSetpoints(free);
    for (const InFlightFrame &f : lost) {
        ++m_counters.replyTimeouts;
        onLost(f);
    }
    followFirmwareState(firmware, proto::Code::Ok);
    if (answered)
        onAnswered(*answered, firmware, error, nextSeq);
}

void RobotLink::onAnswered(const InFlightFrame &frame, proto::State firmware, proto::Code error,
                           std::uint16_t nextSeq)
{
    switch (frame.type) {
    case proto::MsgType::Setpoints:
        onSetpointsReply(error, nextSeq);
        return;
    case proto::MsgType::Config:
        if (error == proto::Code::Ok || !m_transport)
            return;
        if (error == proto::Code::Stopped && m_state == LinkState::Connecting) {
            m_handshakeHeld = true;
            return;
        }
        fail(LinkErrorKind::ConfigRejected,
             QStringLiteral("the firmware on %1 rejected the configuration of joint %2: %3")
                 .arg(m_info.displayName)
                 .arg(frame.joint + 1)
                 .arg(QString::fromLatin1(proto::codeName(error))));
        closeTransport(QStringLiteral("configuration rejected"));
        return;
    default:
        break;
    }
    const auto goal = goalOf(frame.type);
    // CLEAR refused while the STOP button on the robot is pressed: STATUS reports the button.
    if (!goal || error == proto::Code::Ok || error == proto::Code::StopButton || firmware == *goal)
        return;
    if (frame.type == proto::MsgType::Start)
        abortPlan();
    fail(LinkErrorKind::CommandRejected, QStringLiteral("the firmware rejected %1: %2")
                                             .arg(typeName(frame.type), QString::fromLatin1(proto::codeName(error))));
}

void RobotLink::onLost(const InFlightFrame &frame)
{
    if (!m_transport)
        return;
    switch (frame.type) {
    case proto::MsgType::Setpoints:
        // Later batches in flight will be NAKed SEQ_GAP and rewind the stream themselves.
        if (m_planActive && m_window.setpoints() == 0) {
            m_counters.resentSetpoints += static_cast<int>(m_stream.sent() - m_stream.acknowledged());
            m_stream.rewindTo(m_stream.seqOf(m_stream.acknowledged()));
        }
        return;
    case proto::MsgType::Config:
        if (frame.attempt < kCommandAttempts && m_state == LinkState::Connecting) {
            sendConfig(frame.joint, frame.attempt + 1);
            return;
        }
        fail(LinkErrorKind::ConfigRejected,
             QStringLiteral("no reply from %1 to the configuration of joint %2 after %3 attempts")
                 .arg(m_info.displayName)
                 .arg(frame.joint + 1)
                 .arg(frame.attempt));
        closeTransport(QStringLiteral("configuration not acknowledged"));
        return;
    default:
        break;
    }
    if (!goalOf(frame.type) || frame.type != m_lastStateCommand
        || (frame.type == proto::MsgType::Start && !m_planActive))
        return;
    if (frame.attempt < kCommandAttempts) {
        sendCommand(frame.type, frame.attempt + 1);
        return;
    }
    fail(LinkErrorKind::CommandRejected,
         QStringLiteral("no reply from %1 to %2 after %3 attempts")
             .arg(m_info.displayName, typeName(frame.type))
             .arg(frame.attempt));
}

void RobotLink::onStatus(const proto::Frame &frame)
{
    proto::Status status;
    if (!status.unpack(frame.body, frame.bodyLength))
        return;
    Telemetry &t = m_telemetry;
    t.firmwareState = status.state;
    t.fault = status.fault;
    t.configured = status.flags & proto::kFlagConfigured;
    t.imuOk = status.flags & proto::kFlagImuOk;
    t.starved = status.flags & proto::kFlagStarved;
    t.servosPowered = status.flags & proto::kFlagServosPowered;
    t.stopLatched = status.flags & proto::kFlagStopLatched;
    t.stopButton = status.flags & proto::kFlagStopButton;
    if (m_handshakeHeld && !t.stopButton && m_state == LinkState::Connecting) {
        m_handshakeHeld = false;
        sendHandshake();
    }
    for (int j = 0; j < kJointCount; ++j)
        t.commandedDeg[j] = fromCdeg(status.commandedCdeg[j]);
    t.bufferFill = status.bufferFill;
    t.freeSetpoints = status.freeSetpoints;
    t.lastApplied = status.lastApplied;
    for (std::size_t i = 0; i < 3; ++i)
        t.accelMg[i] = status.accelMg[i];
    t.underruns = status.underruns;
    t.clamped = status.clamped;
    t.rateLimited = status.rateLimited;
    t.fwRxCrcErrors = status.rxCrcErrors;
    t.fwRxFramingErrors = status.rxFramingErrors;
    t.fwRxOverlong = status.rxOverlong;
    t.fwRxMessageErrors = status.rxMessageErrors;
    t.fwTxDropped = status.txDropped;
    t.uptimeMs = status.uptimeMs;
    m_window.setFreeSetpoints(status.freeSetpoints);
    followFirmwareState(status.state, status.fault);
    trackStatus(status);
    t.host = m_counters;
    emit telemetry(t);
}

void RobotLink::followFirmwareState(proto::State firmware, proto::Code fault)
{
    if (m_state == LinkState::Connecting || m_state == LinkState::Disconnected)
        return; // the handshake's STOP and CLEAR pass through these states on purpose
    switch (firmware) {
    case proto::State::Stopped:
        if (m_state != LinkState::Stopped) {
            abortPlan();
            setState(LinkState::Stopped);
            emit stopped();
        }
        break;
    case proto::State::Fault:
        if (m_state != LinkState::Faulted) {
            abortPlan();
            setState(LinkState::Faulted);
            fail(LinkErrorKind::FirmwareFault,
                 QStringLiteral("the firmware on %1 latched a fault%2; clear it to go on")
                     .arg(m_info.displayName,
                          fault == proto::Code::Ok ? QString()
                                                   : QStringLiteral(" (%1)").arg(QString::fromLatin1(proto::codeName(fault)))));
        }
        break;
    case proto::State::Idle:
        if (m_state == LinkState::Stopped || m_state == LinkState::Faulted)
            setState(LinkState::Ready);
        break;
    case proto::State::Running:
        if (m_state == LinkState::Starting && m_startSent) {
            setState(LinkState::Running);
            emit started();
        } else if (m_state == LinkState::Paused) {
            setState(LinkState::Running);
        }
        break;
    case proto::State::Paused:
        if (m_state == LinkState::Running)
            setState(LinkState::Paused);
        break;
    }
}

} // namespace spoonbot::link
