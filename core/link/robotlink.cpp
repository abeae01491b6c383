#include "link/robotlink.h"

#include "link/linkconstants.h"
#include "ports/portdiscovery.h"

namespace spoonbot::link {

namespace {

LinkErrorKind errorKindOf(TransportFailure failure)
{
    switch (failure) {
    case TransportFailure::Missing: return LinkErrorKind::PortMissing;
    case TransportFailure::Busy: return LinkErrorKind::PortBusy;
    case TransportFailure::Permission: return LinkErrorKind::PermissionDenied;
    case TransportFailure::Lost: return LinkErrorKind::PortLost;
    }
    return LinkErrorKind::PortLost;
}

} // namespace

RobotLink::RobotLink(TransportFactory factory, QObject *parent)
    : QObject(parent), m_factory(std::move(factory))
{
    qRegisterMetaType<LinkError>();
    qRegisterMetaType<LinkInfo>();
    qRegisterMetaType<Telemetry>();
    qRegisterMetaType<PlanSummary>();
    m_wallClock.start();
    m_serviceTimer.setInterval(kServiceIntervalMs);
    connect(&m_serviceTimer, &QTimer::timeout, this, &RobotLink::service);
}

RobotLink::~RobotLink()
{
    disconnectFrom();
}

void RobotLink::setClock(std::function<qint64()> nowMs)
{
    m_clock = std::move(nowMs);
    m_serviceTimer.stop();
}

qint64 RobotLink::nowMs() const
{
    return m_clock ? m_clock() : m_wallClock.elapsed();
}

void RobotLink::setState(LinkState state)
{
    if (state == m_state)
        return;
    m_state = state;
    emit stateChanged(state);
}

void RobotLink::fail(LinkErrorKind kind, const QString &message)
{
    emit errorOccurred(LinkError{kind, message});
}

void RobotLink::connectTo(const QString &portName, const RobotModel &model)
{
    disconnectFrom();
    if (!acceptModel(model))
        return;
    m_portName = portName;
    m_info = LinkInfo{};
    m_info.portName = portName;
    m_info.displayName = ports::isSimulatedPort(portName) ? ports::simulatedRobotName() : portName;
    m_transport = m_factory(portName);
    connect(m_transport.get(), &Transport::bytesReceived, this, &RobotLink::onBytes);
    connect(m_transport.get(), &Transport::lost, this, [this](const QString &message) {
        fail(LinkErrorKind::PortLost, message);
        closeTransport(message);
    });
    TransportFailure failure = TransportFailure::Lost;
    QString message;
    if (!m_transport->open(failure, message)) {
        m_transport.reset();
        fail(errorKindOf(failure), message);
        return;
    }
    m_decoder = proto::FrameDecoder();
    m_counters = LinkCounters{};
    m_telemetry = Telemetry{};
    m_window.clear();
    m_helloSeen = false;
    m_handshakeHeld = false;
    m_helloRequests = 0;
    m_configAckedMask = 0;
    m_configPending = m_reconfiguring = false;
    m_peakInFlightBytes = 0;
    m_openedMs = m_lastSentMs = m_lastHeardMs = nowMs();
    m_transport->write(QByteArray(1, static_cast<char>(proto::kDelimiter))); // resynchronise
    setState(LinkState::Connecting);
    if (!m_clock)
        m_serviceTimer.start();
}

void RobotLink::disconnectFrom()
{
    if (!m_transport)
        return;
    if (m_planActive)
        sendCommand(proto::MsgType::Stop);
    closeTransport(QStringLiteral("disconnected from %1").arg(m_info.displayName));
}

void RobotLink::closeTransport(const QString &reason)
{
    if (!m_transport)
        return;
    m_serviceTimer.stop();
    m_transport->close();
    // Deleted later: this may run inside the transport's own signal.
    m_transport.release()->deleteLater();
    m_window.clear();
    m_planActive = false;
    setState(LinkState::Disconnected);
    emit disconnected(reason);
}

void RobotLink::onBytes(const QByteArray &bytes)
{
    for (const char byte : bytes) {
        if (!m_transport)
            return; // a frame closed the link
        switch (m_decoder.feed(static_cast<std::uint8_t>(byte))) {
        case proto::FrameDecoder::Result::FrameReady: onFrame(m_decoder.frame()); break;
        case proto::FrameDecoder::Result::Error: break; // counted by the decoder
        case proto::FrameDecoder::Result::Pending: break;
        }
    }
    m_counters.rxCrcErrors = m_decoder.crcErrors();
    m_counters.rxFramingErrors = m_decoder.framingErrors() + m_decoder.overlongErrors();
    m_counters.rxMessageErrors = m_decoder.messageErrors();
    if (m_transport)
        pump();
}

void RobotLink::onFrame(const proto::Frame &frame)
{
    m_lastHeardMs = nowMs();
    switch (static_cast<proto::MsgType>(frame.type)) {
    case proto::MsgType::Hello: onHello(frame); break;
    case proto::MsgType::ConfigAck: onConfigAck(frame); break;
    case proto::MsgType::Ack:
    case proto::MsgType::Nak: onReply(frame); break;
    case proto::MsgType::Status: onStatus(frame); break;
    default: ++m_counters.rxMessageErrors; break; // host-to-firmware types never come back
    }
}

void RobotLink::onHello(const proto::Frame &frame)
{
    proto::Hello hello;
    if (!hello.unpack(frame.body, frame.bodyLength))
        return;
    std::vector<InFlightFrame> lost;
    const auto request = m_window.answer(frame.seq, lost);
    for (const InFlightFrame &f : lost)
        onLost(f);
    const bool answersRequest = request && request->type == proto::MsgType::HelloRequest;
    if (m_helloSeen && answersRequest)
        return;
    if (m_helloSeen) {
        // Unsolicited HELLO: the board restarted (watchdog, brown-out). Configure it again.
        abortPlan();
        fail(LinkErrorKind::FirmwareRestarted,
             QStringLiteral("the firmware on %1 restarted; configuring it again").arg(m_info.displayName));
    }
    if (hello.protocolVersion != proto::kProtocolVersion || hello.jointCount != proto::kJointCount) {
        fail(LinkErrorKind::VersionMismatch,
             QStringLiteral("the firmware on %1 speaks protocol %2 for %3 joints; this spoonbot needs "
                            "protocol %4 for %5 joints: flash the firmware of this release")
                 .arg(m_info.displayName)
                 .arg(hello.protocolVersion)
                 .arg(hello.jointCount)
                 .arg(proto::kProtocolVersion)
                 .arg(proto::kJointCount));
        closeTransport(QStringLiteral("protocol version mismatch"));
        return;
    }
    m_helloSeen = true;
    m_info.firmwareVersion = QStringLiteral("%1.%2.%3")
                                 .arg(hello.firmwareMajor)
                                 .arg(hello.firmwareMinor)
                                 .arg(hello.firmwarePatch);
    m_info.bufferSetpoints = hello.bufferSetpoints;
    m_info.bufferBytes = hello.bufferBytes;
    m_info.servoPeriodMs = hello.servoPeriodMs;
    m_info.hostTimeoutMs = hello.hostTimeoutMs;
    m_info.maxSetpointsPerFrame = hello.maxSetpointsPerFrame;
    m_window.setWindowBytes(static_cast<std::uint16_t>(hello.bufferBytes));
    m_window.setFreeSetpoints(0); // known from the first reply
    setState(LinkState::Connecting);
    sendHandshake();
}

void RobotLink::sendHandshake()
{
    // A known state whatever the board was doing: hold, flush, IDLE; then the calibration.
    m_configAckedMask = 0;
    sendCommand(proto::MsgType::Stop);
    sendCommand(proto::MsgType::Clear);
    for (int j = 0; j < kJointCount; ++j)
        sendConfig(j, 1);
}

void RobotLink::serviceConnecting(qint64 now)
{
    if (m_helloSeen)
        return;
    const qint64 sinceOpenMs = now - m_openedMs;
    if (sinceOpenMs >= kHelloTimeoutMs) {
        fail(LinkErrorKind::NoFirmware,
             QStringLiteral("no HELLO from %1 within %2 ms: is the spoonbot firmware flashed on it "
                            "(115200 baud)?")
                 .arg(m_info.displayName)
                 .arg(kHelloTimeoutMs));
        closeTransport(QStringLiteral("no firmware answered"));
        return;
    }
    if (sinceOpenMs >= kFirstHelloRequestMs + m_helloRequests * kHelloRequestIntervalMs) {
        ++m_helloRequests;
        sendFrame(proto::MsgType::HelloRequest, nullptr, 0, InFlightFrame{});
    }
}

void RobotLink::service()
{
    if (!m_transport)
        return;
    const qint64 now = nowMs();
    if (m_state == LinkState::Connecting)
        serviceConnecting(now);
    if (!m_transport)
        return;
    for (const InFlightFrame &frame : m_window.expire(now, proto::kReplyTimeoutMs)) {
        ++m_counters.replyTimeouts;
        onLost(frame);
    }
    if (m_helloSeen && now - m_lastHeardMs >= kFirmwareSilenceMs) {
        fail(LinkErrorKind::FirmwareSilent,
             QStringLiteral("no frame from the firmware on %1 for %2 ms")
                 .arg(m_info.displayName)
                 .arg(now - m_lastHeardMs));
        closeTransport(QStringLiteral("the firmware stopped answering"));
        return;
    }
    reconfigureIfPending();
    pump();
    if (m_transport && m_helloSeen && now - m_lastSentMs >= kHeartbeatIdleMs)
        sendCommand(proto::MsgType::Heartbeat);
}

} // namespace spoonbot::link
