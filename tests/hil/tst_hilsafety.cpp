// The real firmware on an emulated ATmega2560: a silent host makes the arm hold within
// 300 ms and fault (STOP: tst_hilstop). Latencies are measured in emulated time (harness
// report) and printed for the record.

#include "hiltestsupport.h"
#include "holdlatency.h"
#include "common/testmain.h"

using namespace spoonbot::test;

namespace {
constexpr double kFrameUs = 20000.0;      //!< [us] servo period
constexpr double kHostTimeoutUs = 300000; //!< [us] PROTOCOL.md host-silence timeout
//! The firmware's 1 ms clock and the frame's last bytes arriving after its first [us].
constexpr double kClockSlackUs = 2000;
} // namespace

class TestHilSafety : public QObject
{
    Q_OBJECT

private slots:
    void init() { HIL_START(m_session); }
    void cleanup() { m_session.reset(); }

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
    // The controller holds as soon as 300 ms of silence have passed on its 1 ms clock
    // (tst_hilstop asserts the 1 ms bound on that).
    const double lastNewUs = lastChangeUs(m_session->pwm()) - lastHostUs;
    qInfo("host silent -> last new pulse frame starts %.1f ms, first held frame %.1f ms after",
          lastNewUs / 1000.0, (lastNewUs + kFrameUs) / 1000.0);
    QVERIFY2(lastNewUs > kHostTimeoutUs - 2 * kFrameUs,
             "the arm must keep moving until the timeout (setpoints were buffered)");
    QVERIFY2(lastNewUs <= kHostTimeoutUs + kFrameUs + kClockSlackUs,
             qPrintable(QStringLiteral("still moving %1 ms after the host fell silent")
                            .arg(lastNewUs / 1000.0)));
    for (int j = 0; j < proto::kJointCount; ++j)
        QVERIFY(m_session->pulseAt(j, m_session->nowUs()) > 0.0);
}

SPOONBOT_TEST_MAIN_CORE(TestHilSafety)
#include "tst_hilsafety.moc"

