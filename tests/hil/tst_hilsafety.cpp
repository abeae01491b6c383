// The real firmware on an emulated ATmega2560: STOP latches within one servo period and
// a silent host makes the arm hold within 300 ms and fault. Latencies are measured in
// emulated time (harness report) and printed for the record.

#include "hiltestsupport.h"
#include "pulsechanges.h"
#include "common/testmain.h"

using namespace spoonbot::test;

namespace {
constexpr double kFrameUs = 20000.0;      //!< [us] servo period
constexpr double kHostTimeoutUs = 300000; //!< [us] PROTOCOL.md host-silence timeout
//! The firmware's 1 ms clock and the frame's last bytes arriving after its first [us].
constexpr double kClockSlackUs = 2000;
//! PROTOCOL.md's bound on the hold after host silence: 300 ms + one frame + 1 ms [us].
constexpr double kSilenceBoundUs = kHostTimeoutUs + kFrameUs + 1000;

//! Start of the last frame with a new pulse width on any joint [us] (pulsechanges.h).
double lastChangeUs(const QList<PwmEvent> &pwm)
{
    PulseChanges changes;
    for (const PwmEvent &e : pwm)
        changes.add(e.tUs, e.joint, e.pulseUs);
    return changes.lastUs();
}
} // namespace

class TestHilSafety : public QObject
{
    Q_OBJECT

private slots:
    void init() { HIL_START(m_session); }
    void cleanup() { m_session.reset(); }

    void stopLatchesWithinOneServoPeriod();
    void hostSilenceHoldsAndFaults();

private:
    //! Configures, then streams a long ramp (every frame moves) and lets it play.
    void startMoving();

    std::unique_ptr<HilSession> m_session;
};

void TestHilSafety::startMoving()
{
    QVERIFY(m_session->configureAll(roomyConfig()));
    m_session->setHeartbeat(true);
    QVERIFY(m_session->stream(ramp(int(m_session->hello().bufferSetpoints), 20), 0, 8));
    // Moving for a while, with a full second of setpoints still buffered.
    const double since = m_session->nowUs();
    QVERIFY(m_session->waitUntilUs(since + 100000.0));
    QVERIFY(lastChangeUs(m_session->pwm()) > since);
}

void TestHilSafety::stopLatchesWithinOneServoPeriod()
{
    startMoving();
    if (QTest::currentTestFailed())
        return;
    const uint8_t stopSeq = m_session->sendCommand(proto::MsgType::Stop);
    const qint64 stopLastByte = m_session->bytesSent() - 1;
    const auto reply = m_session->waitReply(stopSeq);
    QVERIFY(reply);
    const auto ack = unpackFrame<proto::Ack>(*reply);
    QVERIFY(ack);
    QCOMPARE(ack->state, proto::State::Stopped);
    const double stopUs = m_session->rxTimeUs(stopLastByte);
    QVERIFY(stopUs > 0.0);

    const auto latched = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return (s.flags & proto::kFlagStopLatched) != 0;
    });
    QVERIFY(latched);
    QCOMPARE(latched->bufferFill, uint8_t{0});
    QVERIFY(m_session->waitUntilUs(stopUs + 500000.0));

    // A width decided at a tick is emitted from the next frame on, so the setpoint of
    // the last tick before STOP may still appear in the frame after it; none decided
    // after STOP may. The frame after the last change is the first that holds. Measured
    // over 80 runs: 3.8-20.7 ms.
    const double lastNewUs = lastChangeUs(m_session->pwm()) - stopUs;
    qInfo("STOP -> last new pulse frame starts %.1f ms, first held frame %.1f ms after",
          lastNewUs / 1000.0, (lastNewUs + kFrameUs) / 1000.0);
    QVERIFY2(lastNewUs <= kFrameUs + kClockSlackUs,
             qPrintable(QStringLiteral("pulses changed %1 ms after STOP").arg(lastNewUs / 1000.0)));
    // Held, not unpowered: every joint still pulses.
    for (int j = 0; j < proto::kJointCount; ++j)
        QVERIFY(m_session->pulseAt(j, m_session->nowUs()) > 0.0);

    // Latched: START is refused until CLEAR.
    const auto refused = m_session->waitReply(m_session->sendCommand(proto::MsgType::Start));
    QVERIFY(refused);
    const auto nak = unpackFrame<proto::Nak>(*refused);
    QVERIFY(nak);
    QCOMPARE(nak->error, proto::Code::Stopped);
}

void TestHilSafety::hostSilenceHoldsAndFaults()
{
    startMoving();
    if (QTest::currentTestFailed())
        return;
    const int from = m_session->frameCount();
    m_session->setHeartbeat(false);
    const auto faulted = m_session->waitStatus(from, [](const proto::Status &s) {
        return s.state == proto::State::Fault;
    });
    QVERIFY(faulted);
    QCOMPARE(faulted->fault, proto::Code::HostSilent);
    QCOMPARE(faulted->bufferFill, uint8_t{0});

    const double lastHostUs = m_session->lastByteUs();
    QVERIFY(m_session->waitUntilUs(lastHostUs + 800000.0));
    // The controller holds from the first check at or after 300 ms of silence (1 ms
    // clock), counted from the last byte's receive interrupt; the width of the tick before
    // it is emitted one frame later (PROTOCOL.md).
    const double lastNewUs = lastChangeUs(m_session->pwm()) - lastHostUs;
    qInfo("host silent -> last new pulse frame starts %.1f ms, first held frame %.1f ms after",
          lastNewUs / 1000.0, (lastNewUs + kFrameUs) / 1000.0);
    // No earlier than 299 ms (the 1 ms clock), less 0.5 ms for the estimate of when the
    // UART delivered the last byte.
    QVERIFY2(lastNewUs > kHostTimeoutUs - 1500,
             "the arm must keep moving until the timeout (setpoints were buffered)");
    QVERIFY2(lastNewUs <= kSilenceBoundUs,
             qPrintable(QStringLiteral("still moving %1 ms after the host fell silent")
                            .arg(lastNewUs / 1000.0)));
    for (int j = 0; j < proto::kJointCount; ++j)
        QVERIFY(m_session->pulseAt(j, m_session->nowUs()) > 0.0);
}

SPOONBOT_TEST_MAIN_CORE(TestHilSafety)
#include "tst_hilsafety.moc"

