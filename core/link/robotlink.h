#pragma once
// The host side of the robot link: connects to the firmware over a Transport (serial port
// or the simulated robot), configures it from the RobotModel, streams ExecutablePlans under
// the firmware's credit-based flow control, and reports what happens by signals named after
// facts. Never blocks: everything runs from the transport's signals and a service timer
// (or, for deterministic tests, an explicit clock and service() calls).

#include "common/error.h"
#include "link/executableplan.h"
#include "link/inflightwindow.h"
#include "link/linktypes.h"
#include "link/setpointstream.h"
#include "link/transport.h"
#include "protocol/framedecoder.h"
#include "protocol/messages.h"
#include "robot/robotmodel.h"

#include <QByteArray>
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
    const RobotModel &model() const { return m_model; }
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
    const LinkInfo &info() const { return m_info; }
    const Telemetry &lastTelemetry() const { return m_telemetry; }
    const LinkCounters &counters() const { return m_counters; }
    //! Most wire bytes ever unanswered at once, and the window the firmware advertised.
    int peakInFlightBytes() const { return m_peakInFlightBytes; }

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
    // robotlink.cpp: connection, handshake, frame dispatch.
    qint64 nowMs() const;
    void setState(LinkState state);
    void fail(LinkErrorKind kind, const QString &message);
    void closeTransport(const QString &reason);
    void onBytes(const QByteArray &bytes);
    void onFrame(const proto::Frame &frame);
    void onHello(const proto::Frame &frame);
    void onConfigAck(const proto::Frame &frame);
    void onReply(const proto::Frame &frame);
    void onStatus(const proto::Frame &frame);
    void followFirmwareState(proto::State firmware, proto::Code fault);
    void sendHandshake();
    void serviceConnecting(qint64 now);

    // robotlinkconfig.cpp: the model on the wire.
    //! Takes `model` if every joint fits the wire; else errorOccurred and false.
    bool acceptModel(const RobotModel &model);
    void reconfigureIfPending();
    void sendConfig(int joint, int attempt);

    // robotlinkframes.cpp: sending, replies and losses.
    //! The wire bytes (COBS + CRC) of the next frame, numbered m_txSeq; the one place frames are encoded.
    QByteArray encodeNextFrame(proto::MsgType type, const std::uint8_t *body, std::uint8_t length) const;
    std::uint16_t sendFrame(proto::MsgType type, const std::uint8_t *body, std::uint8_t length,
                            InFlightFrame record);
    //! Sends wire bytes from encodeNextFrame() and records them in flight.
    std::uint16_t sendEncoded(proto::MsgType type, const QByteArray &wire, InFlightFrame record);
    void sendCommand(proto::MsgType type, int attempt = 1);
    void onAnswered(const InFlightFrame &frame, proto::State firmware, proto::Code error,
                    std::uint16_t nextSeq);
    void onLost(const InFlightFrame &frame);

    // robotlinkstream.cpp: plan execution.
    void pump();
    void onSetpointsReply(proto::Code error, std::uint16_t nextSeq);
    void trackStatus(const proto::Status &status);
    void finishPlan();
    void abortPlan();

    TransportFactory m_factory;
    std::unique_ptr<Transport> m_transport;
    RobotModel m_model;
    QString m_portName;
    LinkState m_state = LinkState::Disconnected;
    LinkInfo m_info;
    Telemetry m_telemetry;
    LinkCounters m_counters;
    proto::FrameDecoder m_decoder;
    InFlightWindow m_window;
    std::uint8_t m_txSeq = 0;
    qint64 m_openedMs = 0;          //!< [ms]
    qint64 m_lastSentMs = 0;        //!< [ms]
    qint64 m_lastHeardMs = 0;       //!< [ms] last valid firmware frame
    int m_helloRequests = 0;
    bool m_helloSeen = false;
    //! The handshake's CONFIG was refused STOPPED: the STOP button on the robot is pressed
    //! (its CLEAR was refused too); the handshake runs again once STATUS says it is released.
    bool m_handshakeHeld = false;
    //! The newest command sent that sets a firmware state (STOP, CLEAR, START...): a lost
    //! older one is superseded and never resent, so a late STOP cannot follow its CLEAR.
    proto::MsgType m_lastStateCommand = proto::MsgType::Heartbeat;
    std::uint8_t m_configAckedMask = 0;
    bool m_configPending = false;   //!< the model changed since the firmware's last CONFIG
    bool m_reconfiguring = false;   //!< the CONFIGs in flight are a model change, not a connection
    int m_peakInFlightBytes = 0;    //!< [bytes]

    // The plan being executed.
    bool m_planActive = false;      //!< setpoints still to stream or to be played
    ExecutablePlan m_plan;
    std::vector<JointVector> m_planDeg; //!< [deg] setpoints as sampled
    SetpointStream m_stream;
    std::uint16_t m_nextPlanSeq = 0;
    bool m_startSent = false;
    bool m_wasStarved = false;
    PlanSummary m_summary;
    LinkCounters m_countersAtStart;   //!< for the plan's own counts
    int m_fwCrcErrorsAtStart = 0;

    std::function<qint64()> m_clock;
    QElapsedTimer m_wallClock;
    QTimer m_serviceTimer;
};

} // namespace spoonbot::link
