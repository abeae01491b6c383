// The real firmware on an emulated ATmega2560: STOP latches within one servo period and
// a silent host makes the arm hold within 300 ms and fault. Latencies are measured in
// emulated time (harness report) and printed for the record.

#include "hiltestsupport.h"
#include "common/testmain.h"

using namespace spoonbot::test;

namespace {
constexpr double kFrameUs = 20000.0;      //!< [us] servo period
constexpr double kHostTimeoutUs = 300000; //!< [us] PROTOCOL.md host-silence timeout

//! Start of the last frame whose pulse differs from the one before, on any joint [us].
//! The harness reports changes only, so this is the last event.
double lastChangeUs(const QList<PwmEvent> &pwm)
{
    return pwm.isEmpty() ? -1.0 : pwm.last().tUs;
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
    m_session->setHeartbeat(false); // so the next bytes into the UART are the STOP
    const int rxBefore = int(m_session->rxTimesUs().size());
    const auto reply = m_session->waitReply(m_session->sendCommand(proto::MsgType::Stop));
    QVERIFY(reply);
    const auto ack = unpackFrame<proto::Ack>(*reply);
    QVERIFY(ack);
    QCOMPARE(ack->state, proto::State::Stopped);
    QVERIFY(QTest::qWaitFor([&] { return int(m_session->rxTimesUs().size()) > rxBefore; },
                            HilSession::kWaitMs));
    const double stopUs = m_session->rxTimesUs()[rxBefore];

    m_session->setHeartbeat(true);
    const auto latched = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return (s.flags & proto::kFlagStopLatched) != 0;
    });
    QVERIFY(latched);
    QCOMPARE(latched->bufferFill, uint8_t{0});
    QVERIFY(m_session->waitUntilUs(stopUs + 500000.0));

    // The first frame that repeats its predecessor is where the arm holds.
    const double latencyUs = lastChangeUs(m_session->pwm()) + kFrameUs - stopUs;
    qInfo("STOP latency (STOP into the UART -> first held frame): %.1f ms", latencyUs / 1000.0);
    QVERIFY2(latencyUs > 0.0 && latencyUs <= kFrameUs,
             qPrintable(QStringLiteral("the arm held %1 ms after STOP").arg(latencyUs / 1000.0)));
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

    const double lastHostUs = m_session->rxTimesUs().last();
    QVERIFY(m_session->waitUntilUs(lastHostUs + 800000.0));
    const double holdUs = lastChangeUs(m_session->pwm()) + kFrameUs - lastHostUs;
    qInfo("heartbeat-loss hold (last host byte -> first held frame): %.1f ms", holdUs / 1000.0);
    QVERIFY2(holdUs > kHostTimeoutUs - kFrameUs,
             "the arm must keep moving until the timeout (setpoints were buffered)");
    QVERIFY2(holdUs <= kHostTimeoutUs + kFrameUs,
             qPrintable(QStringLiteral("still moving %1 ms after the host fell silent")
                            .arg(holdUs / 1000.0)));
    for (int j = 0; j < proto::kJointCount; ++j)
        QVERIFY(m_session->pulseAt(j, m_session->nowUs()) > 0.0);
}

SPOONBOT_TEST_MAIN_CORE(TestHilSafety)
#include "tst_hilsafety.moc"
