// RobotLink: what each frame from the firmware means for the link — HELLO, CONFIG_ACK,
// ACK/NAK of what was sent, lost replies and STATUS.

#include "link/commandgoal.h"
#include "link/linkconstants.h"
#include "link/robotlink.h"
#include "link/statustelemetry.h"

namespace spoonbot::link {

void RobotLink::onFrame(const proto::Frame &frame)
{
    switch (static_cast<proto::MsgType>(frame.type)) {
    case proto::MsgType::Hello: onHello(frame); break;
    case proto::MsgType::ConfigAck: onConfigAck(frame); break;
    case proto::MsgType::Ack:
    case proto::MsgType::Nak: onReply(frame); break;
    case proto::MsgType::Status: onStatus(frame); break;
    default: m_channel.countUnexpected(); break; // host-to-firmware types never come back
    }
}

void RobotLink::onHello(const proto::Frame &frame)
{
    std::vector<InFlightFrame> lost;
    const Handshake::Hello hello = m_handshake.onHello(frame, lost);
    onLost(lost);
    switch (hello) {
    case Handshake::Hello::Ignored:
        return;
    case Handshake::Hello::Mismatch:
        fail(LinkErrorKind::VersionMismatch, m_handshake.message());
        closeTransport(QStringLiteral("protocol version mismatch"));
        return;
    case Handshake::Hello::Restarted:
        // Unsolicited HELLO: the board restarted (watchdog, brown-out); the handshake
        // configures it again.
        m_streamer.abort();
        fail(LinkErrorKind::FirmwareRestarted,
             QStringLiteral("the firmware on %1 restarted; configuring it again").arg(info().displayName));
        break;
    case Handshake::Hello::Configuring:
        break;
    }
    setState(LinkState::Connecting);
}

void RobotLink::onConfigAck(const proto::Frame &frame)
{
    std::vector<InFlightFrame> lost;
    const Handshake::ConfigAck ack = m_handshake.onConfigAck(frame, m_state == LinkState::Connecting, lost);
    onLost(lost);
    if (ack == Handshake::ConfigAck::Pending)
        return;
    setState(LinkState::Ready);
    if (ack == Handshake::ConfigAck::Reconfigured)
        emit reconfigured();
    else
        emit connected(info());
}

void RobotLink::onReply(const proto::Frame &frame)
{
    std::vector<InFlightFrame> lost;
    const std::optional<Reply> reply = m_channel.reply(frame, lost);
    if (!reply)
        return;
    onLost(lost);
    followFirmwareState(reply->firmware, proto::Code::Ok);
    if (reply->answered)
        onAnswered(*reply->answered, *reply);
}

void RobotLink::onAnswered(const InFlightFrame &frame, const Reply &reply)
{
    switch (frame.type) {
    case proto::MsgType::Setpoints:
        if (!m_streamer.onReply(reply.error, reply.nextSeq)) {
            m_channel.sendCommand(proto::MsgType::Stop);
            fail(LinkErrorKind::CommandRejected,
                 QStringLiteral("the firmware rejected setpoints (%1); the plan was stopped")
                     .arg(QString::fromLatin1(proto::codeName(reply.error))));
        }
        return;
    case proto::MsgType::Config:
        if (reply.error == proto::Code::Ok || !m_transport)
            return;
        if (reply.error == proto::Code::Stopped && m_state == LinkState::Connecting) {
            m_handshake.hold();
            return;
        }
        fail(LinkErrorKind::ConfigRejected,
             QStringLiteral("the firmware on %1 rejected the configuration of joint %2: %3")
                 .arg(info().displayName)
                 .arg(frame.joint + 1)
                 .arg(QString::fromLatin1(proto::codeName(reply.error))));
        closeTransport(QStringLiteral("configuration rejected"));
        return;
    default:
        break;
    }
    const auto goal = goalOf(frame.type);
    // CLEAR refused while the STOP button on the robot is pressed: STATUS reports the button.
    if (!goal || reply.error == proto::Code::Ok || reply.error == proto::Code::StopButton || reply.firmware == *goal)
        return;
    if (frame.type == proto::MsgType::Start)
        m_streamer.abort();
    fail(LinkErrorKind::CommandRejected,
         QStringLiteral("the firmware rejected %1: %2")
             .arg(typeName(frame.type), QString::fromLatin1(proto::codeName(reply.error))));
}

void RobotLink::onLost(const std::vector<InFlightFrame> &frames)
{
    for (const InFlightFrame &frame : frames)
        onLost(frame);
}

void RobotLink::onLost(const InFlightFrame &frame)
{
    if (!m_transport)
        return;
    switch (frame.type) {
    case proto::MsgType::Setpoints:
        m_streamer.onLost();
        return;
    case proto::MsgType::Config:
        if (m_handshake.resendConfig(frame, m_state == LinkState::Connecting))
            return;
        fail(LinkErrorKind::ConfigRejected,
             QStringLiteral("no reply from %1 to the configuration of joint %2 after %3 attempts")
                 .arg(info().displayName)
                 .arg(frame.joint + 1)
                 .arg(frame.attempt));
        closeTransport(QStringLiteral("configuration not acknowledged"));
        return;
    default:
        break;
    }
    if (!goalOf(frame.type) || !m_channel.isNewestStateCommand(frame.type)
        || (frame.type == proto::MsgType::Start && !m_streamer.active()))
        return;
    if (frame.attempt < kCommandAttempts) {
        m_channel.sendCommand(frame.type, frame.attempt + 1);
        return;
    }
    fail(LinkErrorKind::CommandRejected,
         QStringLiteral("no reply from %1 to %2 after %3 attempts")
             .arg(info().displayName, typeName(frame.type))
             .arg(frame.attempt));
}

void RobotLink::onStatus(const proto::Frame &frame)
{
    proto::Status status;
    if (!status.unpack(frame.body, frame.bodyLength))
        return;
    applyStatus(status, m_telemetry);
    if (m_handshake.held() && !m_telemetry.stopButton && m_state == LinkState::Connecting)
        m_handshake.retryAfterHold();
    m_channel.window().setFreeSetpoints(status.freeSetpoints);
    followFirmwareState(status.state, status.fault);
    if (const auto played = m_streamer.track(status, info().servoPeriodMs / 1000.0)) {
        emit progress(played->tS, m_streamer.plan().durationS, QString::fromStdString(played->phase));
        if (played->last)
            finishPlan();
    }
    m_telemetry.host = m_channel.counters();
    emit telemetry(m_telemetry);
}

void RobotLink::finishPlan()
{
    const PlanSummary summary = m_streamer.finish(m_telemetry.fwRxCrcErrors);
    // The end of a plan starves the firmware on purpose; park it in IDLE, holding the pose.
    m_channel.sendCommand(proto::MsgType::Pause);
    m_channel.sendCommand(proto::MsgType::Clear);
    setState(LinkState::Ready);
    emit finished(summary);
}

void RobotLink::followFirmwareState(proto::State firmware, proto::Code fault)
{
    if (m_state == LinkState::Connecting || m_state == LinkState::Disconnected)
        return; // the handshake's STOP and CLEAR pass through these states on purpose
    switch (firmware) {
    case proto::State::Stopped:
        if (m_state != LinkState::Stopped) {
            m_streamer.abort();
            setState(LinkState::Stopped);
            emit stopped();
        }
        break;
    case proto::State::Fault:
        if (m_state != LinkState::Faulted) {
            m_streamer.abort();
            setState(LinkState::Faulted);
            fail(LinkErrorKind::FirmwareFault,
                 QStringLiteral("the firmware on %1 latched a fault%2; clear it to go on")
                     .arg(info().displayName,
                          fault == proto::Code::Ok ? QString()
                                                   : QStringLiteral(" (%1)").arg(QString::fromLatin1(proto::codeName(fault)))));
        }
        break;
    case proto::State::Idle:
        if (m_state == LinkState::Stopped || m_state == LinkState::Faulted)
            setState(LinkState::Ready);
        break;
    case proto::State::Running:
        if (m_state == LinkState::Starting && m_streamer.startSent()) {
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
