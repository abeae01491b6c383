// STOP within a millisecond on the real firmware (emulated ATmega2560): the receive
// interrupt recognises STOP and holds, so no servo frame that starts more than 1 ms after
// STOP's last byte reaches the MCU has a new width, at whatever phase of the 20 ms frame
// STOP arrives. The same for the host-silence fault, counted from its 300 ms timeout. Each run streams a ramp (every frame moves), STOPs at a random moment,
// measures, CLEARs and goes again. SPOONBOT_HIL_RUNS sets the number of runs (the
// `hil-stop-latency` target runs 100 and prints the spread).

#include "hiltestsupport.h"
#include "holdlatency.h"
#include "common/testmain.h"

#include <cmath>
#include <random>

using namespace spoonbot::test;

namespace {
constexpr double kFrameUs = 20000.0; //!< [us] servo period
constexpr double kBoundUs = 1000.0;  //!< [us] issue #16: hold within 1 ms
constexpr double kHostTimeoutUs = 300000.0; //!< [us] PROTOCOL.md
//! The firmware's 1 ms clock: silence is counted in whole milliseconds [us].
constexpr double kClockUs = 1000.0;
constexpr int kDefaultRuns = 8;
} // namespace

class TestHilStop : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { HIL_START(m_session); }
    void cleanupTestCase() { m_session.reset(); }

    void stopHoldsWithinOneMillisecond();
    void hostSilenceHoldsWithinOneMillisecondOfTheTimeout();

private:
    std::unique_ptr<HilSession> m_session;
};

void TestHilStop::stopHoldsWithinOneMillisecond()
{
    QVERIFY(m_session->configureAll(roomyConfig()));
    m_session->setHeartbeat(true);
    std::mt19937 rng(propertySeed());
    QList<double> latenciesMs;
    QList<double> phasesMs;
    const int runs = hilRuns(kDefaultRuns);
    for (int run = 0; run < runs; ++run) {
        QVERIFY(m_session->waitReply(m_session->sendCommand(proto::MsgType::Clear)));
        QVERIFY(m_session->stream(ramp(int(m_session->hello().bufferSetpoints), 20), 0, 8));
        const double movingSince = m_session->nowUs();
        // A random wall-clock wait puts STOP at a random phase of the frame.
        QVERIFY(m_session->waitUntilUs(movingSince + 60000.0));
        HilSession::wait(int(rng() % 40));

        const uint8_t stopSeq = m_session->sendCommand(proto::MsgType::Stop);
        const qint64 stopLastByte = m_session->bytesSent() - 1;
        const auto reply = m_session->waitReply(stopSeq);
        QVERIFY(reply);
        const auto ack = unpackFrame<proto::Ack>(*reply);
        QVERIFY(ack);
        if (ack->state != proto::State::Stopped) {
            // Diagnosis: did the firmware see damaged frames (bytes lost on the way in)?
            const auto status = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &) { return true; });
            QVERIFY(status);
            QFAIL(qPrintable(QStringLiteral("run %1: the reply to STOP (seq %2) says state %3; the firmware "
                                            "counted %4 CRC, %5 framing, %6 overlong, %7 message errors")
                                 .arg(run).arg(stopSeq).arg(int(ack->state)).arg(status->rxCrcErrors)
                                 .arg(status->rxFramingErrors).arg(status->rxOverlong).arg(status->rxMessageErrors)));
        }
        const double stopUs = m_session->earliestArrivalUs(stopLastByte);
        QVERIFY(stopUs > movingSince);
        QVERIFY(m_session->waitUntilUs(stopUs + 5 * kFrameUs));

        const double lastNewUs = lastChangeUs(m_session->pwm()) - stopUs;
        // Frames start where the pwm reports are: the phase STOP arrived at.
        const double frameStartUs = m_session->pwm().last().tUs;
        phasesMs.append(std::fmod(std::fmod(stopUs - frameStartUs, kFrameUs) + kFrameUs, kFrameUs) / 1000.0);
        latenciesMs.append(lastNewUs / 1000.0);
        QVERIFY2(lastNewUs <= kBoundUs,
                 qPrintable(QStringLiteral("run %1: a frame starting %2 ms after STOP had a new width")
                                .arg(run).arg(lastNewUs / 1000.0)));
        // It was moving up to STOP: the frame before STOP (or the one just after) was new.
        QVERIFY2(lastNewUs > -kFrameUs - kBoundUs,
                 qPrintable(QStringLiteral("run %1: no new width within a frame before STOP").arg(run)));
        const auto latched = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
            return (s.flags & proto::kFlagStopLatched) != 0;
        });
        QVERIFY(latched);
        QCOMPARE(latched->bufferFill, uint8_t{0});
        // Held, not unpowered; latched until CLEAR.
        for (int j = 0; j < proto::kJointCount; ++j)
            QVERIFY(m_session->pulseAt(j, m_session->nowUs()) > 0.0);
        const auto refused = m_session->waitReply(m_session->sendCommand(proto::MsgType::Start));
        QVERIFY(refused);
        const auto nak = unpackFrame<proto::Nak>(*refused);
        QVERIFY(nak);
        QCOMPARE(nak->error, proto::Code::Stopped);
    }
    printSpread("STOP's last byte -> start of the last frame with a new width", latenciesMs);
    printSpread("phase of STOP in the servo frame", phasesMs);
}

void TestHilStop::hostSilenceHoldsWithinOneMillisecondOfTheTimeout()
{
    QList<double> latenciesMs;
    const int runs = std::max(1, hilRuns(kDefaultRuns) / 4);
    for (int run = 0; run < runs; ++run) {
        m_session->setHeartbeat(true);
        QVERIFY(m_session->waitReply(m_session->sendCommand(proto::MsgType::Clear)));
        QVERIFY(m_session->stream(ramp(int(m_session->hello().bufferSetpoints), 20), 0, 8));
        QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 60000.0));
        const int from = m_session->frameCount();
        m_session->setHeartbeat(false);
        const double lastByteUs = m_session->earliestArrivalUs(m_session->bytesSent() - 1);
        const auto faulted = m_session->waitStatus(from, [](const proto::Status &s) {
            return s.state == proto::State::Fault;
        });
        QVERIFY(faulted);
        QCOMPARE(faulted->fault, proto::Code::HostSilent);
        QVERIFY(m_session->waitUntilUs(lastByteUs + kHostTimeoutUs + 5 * kFrameUs));
        const double lastNewUs = lastChangeUs(m_session->pwm()) - lastByteUs - kHostTimeoutUs;
        latenciesMs.append(lastNewUs / 1000.0);
        QVERIFY2(lastNewUs <= kClockUs + kBoundUs,
                 qPrintable(QStringLiteral("run %1: a frame starting %2 ms after the timeout had a new width")
                                .arg(run).arg(lastNewUs / 1000.0)));
        QVERIFY2(lastNewUs > -kFrameUs - kClockUs, "the arm must move until the timeout");
    }
    printSpread("host silence timeout (last byte + 300 ms) -> start of the last new frame", latenciesMs);
}

SPOONBOT_TEST_MAIN_CORE(TestHilStop)
#include "tst_hilstop.moc"
