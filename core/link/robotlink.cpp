#include "link/robotlink.h"

#include "link/linkconstants.h"
#include "link/motiongate.h"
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
    if (const VoidResult accepted = m_handshake.acceptModel(model); !accepted) {
        fail(LinkErrorKind::ConfigRejected, QString::fromStdString(accepted.error().message));
        return;
    }
    const QString displayName = ports::isSimulatedPort(portName) ? ports::simulatedRobotName() : portName;
    // Before opening: a port that fails to open is reported by its name.
    m_handshake.begin(portName, displayName, nowMs());
    m_transport = m_factory(portName);
    connect(m_transport.get(), &Transport::bytesReceived, this, [this](const QByteArray &bytes) {
        m_channel.receive(bytes, [this](const proto::Frame &frame) { onFrame(frame); });
        pump();
    });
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
    m_telemetry = Telemetry{};
    m_channel.open(m_transport.get());
    setState(LinkState::Connecting);
    if (!m_clock)
        m_serviceTimer.start();
}

void RobotLink::disconnectFrom()
{
    if (!m_transport)
        return;
    if (m_streamer.active())
        m_channel.sendCommand(proto::MsgType::Stop);
    closeTransport(QStringLiteral("disconnected from %1").arg(info().displayName));
}

void RobotLink::closeTransport(const QString &reason)
{
    if (!m_transport)
        return;
    m_serviceTimer.stop();
    m_transport->close();
    // Deleted later: this may run inside the transport's own signal.
    m_transport.release()->deleteLater();
    m_channel.close();
    m_streamer.abort();
    setState(LinkState::Disconnected);
    emit disconnected(reason);
}

void RobotLink::setModel(const RobotModel &model)
{
    if (const VoidResult accepted = m_handshake.acceptModel(model); !accepted) {
        fail(LinkErrorKind::ConfigRejected, QString::fromStdString(accepted.error().message));
        return;
    }
    reconfigureIfPending();
}

void RobotLink::reconfigureIfPending()
{
    if (!m_handshake.reconfigureDue() || m_state != LinkState::Ready)
        return;
    setState(LinkState::Connecting);
    m_handshake.reconfigure();
}

VoidResult RobotLink::execute(const ExecutablePlan &plan)
{
    const auto reject = [this](Error error) -> VoidResult {
        fail(LinkErrorKind::PlanRejected, QString::fromStdString(error.message));
        return error;
    };
    if (m_state != LinkState::Ready)
        return reject(Error{ErrorCode::Infeasible,
                            "the robot link is " + stateName(m_state).toStdString()
                                + "; a plan needs it ready (connected, idle, no stop or fault latched)",
                            -1});
    MotionGate gate;
    gate.periodS = info().servoPeriodMs / 1000.0;
    gate.limits = model().limits;
    if (m_telemetry.servosPowered)
        gate.holdingDeg = m_telemetry.commandedDeg;
    gate.startToleranceDeg = kStartToleranceDeg;
    gate.maxSetpoints = kMaxPlanSetpoints;
    const Result<std::vector<JointVector>> positions = passGate(plan, gate);
    if (!positions)
        return reject(positions.error());
    m_streamer.begin(plan, *positions, m_telemetry.fwRxCrcErrors);
    setState(LinkState::Starting);
    pump();
    return Done{};
}

void RobotLink::pump()
{
    m_streamer.pump(info().maxSetpointsPerFrame);
}

void RobotLink::stop()
{
    if (!m_transport)
        return;
    m_streamer.abort();
    m_channel.sendCommand(proto::MsgType::Stop); // never waits for credit
}

void RobotLink::pause()
{
    if (m_state == LinkState::Running)
        m_channel.sendCommand(proto::MsgType::Pause);
}

void RobotLink::resume()
{
    if (m_state == LinkState::Paused)
        m_channel.sendCommand(proto::MsgType::Resume);
}

void RobotLink::clearFault()
{
    if (m_state == LinkState::Stopped || m_state == LinkState::Faulted)
        m_channel.sendCommand(proto::MsgType::Clear);
}

void RobotLink::service()
{
    if (!m_transport)
        return;
    const qint64 now = nowMs();
    if (m_state == LinkState::Connecting && !m_handshake.waitForHello(now)) {
        fail(LinkErrorKind::NoFirmware, m_handshake.message());
        closeTransport(QStringLiteral("no firmware answered"));
        return;
    }
    onLost(m_channel.expire());
    if (!m_transport)
        return;
    if (m_handshake.helloSeen() && now - m_channel.lastHeardMs() >= kFirmwareSilenceMs) {
        fail(LinkErrorKind::FirmwareSilent, QStringLiteral("no frame from the firmware on %1 for %2 ms")
                                                .arg(info().displayName)
                                                .arg(now - m_channel.lastHeardMs()));
        closeTransport(QStringLiteral("the firmware stopped answering"));
        return;
    }
    reconfigureIfPending();
    pump();
    if (m_transport && m_handshake.helloSeen() && now - m_channel.lastSentMs() >= kHeartbeatIdleMs)
        m_channel.sendCommand(proto::MsgType::Heartbeat);
}

} // namespace spoonbot::link
