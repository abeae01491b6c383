#pragma once
// The host side of the robot link: connects to the firmware over a Transport (serial port
// or the simulated robot), configures it from the RobotModel, streams ExecutablePlans under
// the firmware's credit-based flow control, and reports what happens by signals named after
// facts. A façade: the frame channel numbers, sends and matches frames, the handshake
// configures, the plan streamer streams; this class keeps the link's state, decides what a
// lost or refused frame means and signals. Never blocks: everything runs from the
// transport's signals and a service timer (or, for deterministic tests, an explicit clock
// and service() calls).

#include "common/error.h"
#include "link/executableplan.h"
#include "link/framechannel.h"
#include "link/handshake.h"
#include "link/linktypes.h"
#include "link/planstreamer.h"
#include "link/transport.h"
#include "protocol/messages.h"
#include "robot/robotmodel.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>
#include <vector>

namespace spoonbot::link {

class RobotLink : public QObject
{
    Q_OBJECT
public:
    explicit RobotLink(TransportFactory factory, QObject *parent = nullptr);
    ~RobotLink() override;

    //! Replaces the wall clock [ms] and the service timer: the owner calls service().
    void setClock(std::function<qint64()> nowMs);

    //! Opens `portName` ("sim" or a device path), waits for HELLO, configures every joint
    //! from `model`. connected() or errorOccurred() + disconnected() follow.
    void connectTo(const QString &portName, const RobotModel &model);
    //! A new robot model (limits, calibration): plans are checked against it at once, and the
    //! firmware gets its CONFIG again as soon as it is idle (after a running plan, or once a
    //! latched stop is cleared); reconfigured() follows. An invalid one changes nothing
    //! (errorOccurred says why).
    void setModel(const RobotModel &model);
    const RobotModel &model() const { return m_handshake.model(); }
    //! Stops any motion (best effort) and closes the port.
    void disconnectFrom();

    //! Checks the plan against the model's limits at the servo period and starts streaming
    //! it; PlanRejected (also signalled) when it violates a limit or the link is not Ready.
    VoidResult execute(const ExecutablePlan &plan);
    //! STOP at once, ahead of anything queued, in any connected state; latched until
    //! clearFault().
    void stop();
    void pause();
    void resume();
    //! Clears a latched STOP or fault: the firmware returns to IDLE, the link to Ready.
    void clearFault();

    //! Timeouts, streaming and heartbeats; called by the service timer or the owner.
    void service();

    LinkState state() const { return m_state; }
    const LinkInfo &info() const { return m_handshake.info(); }
    const Telemetry &lastTelemetry() const { return m_telemetry; }
    const LinkCounters &counters() const { return m_channel.counters(); }
    //! Most wire bytes ever unanswered at once, and the window the firmware advertised.
    int peakInFlightBytes() const { return m_channel.peakInFlightBytes(); }

signals:
    void stateChanged(spoonbot::link::LinkState state);
    void connected(const spoonbot::link::LinkInfo &info);
    void disconnected(const QString &reason);
    void errorOccurred(const spoonbot::link::LinkError &error);
    void telemetry(const spoonbot::link::Telemetry &telemetry);
    //! Time of the last setpoint the firmware played [s] of durationS [s], and its phase.
    void progress(double executedS, double durationS, const QString &phase);
    void started();
    void finished(const spoonbot::link::PlanSummary &summary);
    void stopped();
    //! The firmware acknowledged the CONFIG of a changed model.
    void reconfigured();

private:
    // robotlink.cpp: connection, model, commands, service.
    qint64 nowMs() const;
    void setState(LinkState state);
    void fail(LinkErrorKind kind, const QString &message);
    void closeTransport(const QString &reason);
    void reconfigureIfPending();
    void pump();

    // robotlinkframes.cpp: what each frame from the firmware means.
    void onFrame(const proto::Frame &frame);
    void onHello(const proto::Frame &frame);
    void onConfigAck(const proto::Frame &frame);
    void onReply(const proto::Frame &frame);
    void onAnswered(const InFlightFrame &frame, const Reply &reply);
    void onLost(const std::vector<InFlightFrame> &frames);
    void onLost(const InFlightFrame &frame);
    void onStatus(const proto::Frame &frame);
    void followFirmwareState(proto::State firmware, proto::Code fault);
    void finishPlan();

    TransportFactory m_factory;
    std::unique_ptr<Transport> m_transport;
    LinkState m_state = LinkState::Disconnected;
    Telemetry m_telemetry;
    std::function<qint64()> m_clock;
    QElapsedTimer m_wallClock;
    QTimer m_serviceTimer;
    FrameChannel m_channel{[this] { return nowMs(); }};
    Handshake m_handshake{m_channel};
    PlanStreamer m_streamer{m_channel};
};

} // namespace spoonbot::link
