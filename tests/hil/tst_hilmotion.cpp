// The real firmware on an emulated ATmega2560: a streamed trajectory appears on the PWM
// pins frame by frame, out-of-limit setpoints stay inside the calibration, and an
// underrun holds the pose and is reported.

#include "hiltestsupport.h"
#include "common/testmain.h"

#include <random>

using namespace spoonbot::test;

namespace {
constexpr double kFrameUs = 20000.0; //!< [us] servo period
constexpr double kPulseToleranceUs = 1.0;
} // namespace

class TestHilMotion : public QObject
{
    Q_OBJECT

private slots:
    void init() { HIL_START(m_session); }
    void cleanup() { m_session.reset(); }

    void streamedTrajectoryIsReproducedFrameByFrame();
    void outOfLimitSetpointsStayInsideTheCalibration();
    void underrunHoldsThePoseAndIsReported();

private:
    //! Start of the first frame in which joint 0 pulses [us], or -1.
    double firstPulseUs() const;

    std::unique_ptr<HilSession> m_session;
};

double TestHilMotion::firstPulseUs() const
{
    for (const PwmEvent &event : m_session->pwm()) {
        if (event.joint == 0 && event.pulseUs > 0.0)
            return event.tUs;
    }
    return -1.0;
}

void TestHilMotion::streamedTrajectoryIsReproducedFrameByFrame()
{
    const proto::JointConfig config = roomyConfig();
    QVERIFY(m_session->configureAll(config));
    // A seeded random walk within the velocity limit: every frame a different pulse.
    std::mt19937 random(propertySeed());
    std::uniform_int_distribution<int> stepCdeg(-300, 300);
    QList<SetpointCdeg> setpoints;
    SetpointCdeg pose{};
    for (int k = 0; k < 150; ++k) {
        for (auto &angle : pose)
            angle = static_cast<int16_t>(std::clamp(angle + stepCdeg(random), -8000, 8000));
        setpoints.append(pose);
    }
    m_session->setHeartbeat(true);
    QVERIFY(m_session->stream(setpoints, 1000, 16));
    QVERIFY(QTest::qWaitFor([&] { return firstPulseUs() > 0.0; }, HilSession::kWaitMs));
    const double t0 = firstPulseUs();
    QVERIFY(m_session->waitUntilUs(t0 + (setpoints.size() + 10) * kFrameUs));
    for (int k = 0; k < setpoints.size(); ++k) {
        // Sample the middle of frame k: the pulse of setpoint k must be there.
        const double tUs = t0 + k * kFrameUs + kFrameUs / 2;
        for (int j = 0; j < proto::kJointCount; ++j) {
            const double expected = expectedPulseUs(config, setpoints[k][std::size_t(j)]);
            const double actual = m_session->pulseAt(j, tUs);
            if (std::abs(actual - expected) > kPulseToleranceUs)
                QFAIL(qPrintable(QStringLiteral("frame %1 joint %2: pulse %3 us, expected %4 us")
                                     .arg(k).arg(j).arg(actual).arg(expected)));
        }
    }
}

void TestHilMotion::outOfLimitSetpointsStayInsideTheCalibration()
{
    proto::JointConfig config = roomyConfig();
    config.minAngleCdeg = -4500;
    config.maxAngleCdeg = 3000;
    config.minPulseUs = 1100; // tighter than the angle limits map to (1050 us)
    config.maxPulseUs = 1900;
    QVERIFY(m_session->configureAll(config));
    QList<SetpointCdeg> setpoints;
    for (int k = 0; k < 40; ++k) {
        const int16_t wild = static_cast<int16_t>(k % 2 == 0 ? 17000 - 300 * k : -17000 + 300 * k);
        setpoints.append({wild, int16_t(-wild), 0, int16_t(k * 800 - 16000), 16000});
    }
    m_session->setHeartbeat(true);
    QVERIFY(m_session->stream(setpoints, 0, 8));
    const auto status = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return (s.flags & proto::kFlagStarved) != 0;
    });
    QVERIFY(status);

    const double lowest = std::max(1100.0, expectedPulseUs(config, config.minAngleCdeg));
    const double highest = std::min(1900.0, expectedPulseUs(config, config.maxAngleCdeg));
    int pulses = 0;
    for (const PwmEvent &event : m_session->pwm()) {
        if (event.pulseUs == 0.0)
            continue;
        ++pulses;
        QVERIFY2(event.pulseUs >= lowest - kPulseToleranceUs
                     && event.pulseUs <= highest + kPulseToleranceUs,
                 qPrintable(QStringLiteral("joint %1 pulsed %2 us outside [%3, %4] us")
                                .arg(event.joint).arg(event.pulseUs).arg(lowest).arg(highest)));
    }
    QVERIFY(pulses > 10);
    QVERIFY(status->clamped > 0);
    for (int j = 0; j < proto::kJointCount; ++j)
        QVERIFY(status->commandedCdeg[j] >= config.minAngleCdeg
                && status->commandedCdeg[j] <= config.maxAngleCdeg);
}

void TestHilMotion::underrunHoldsThePoseAndIsReported()
{
    const proto::JointConfig config = roomyConfig();
    QVERIFY(m_session->configureAll(config));
    m_session->setHeartbeat(true);
    const QList<SetpointCdeg> first = ramp(10, 50);
    QVERIFY(m_session->stream(first, 0, 10));
    const auto starved = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return (s.flags & proto::kFlagStarved) != 0;
    });
    QVERIFY(starved);
    QCOMPARE(starved->state, proto::State::Running);
    QCOMPARE(starved->underruns, uint16_t{1});
    QCOMPARE(starved->lastApplied, uint16_t{9});

    // Holding: 300 ms later every joint still pulses the last setpoint's width.
    const double heldSinceUs = m_session->nowUs();
    QVERIFY(m_session->waitUntilUs(heldSinceUs + 300000.0));
    for (int j = 0; j < proto::kJointCount; ++j)
        QCOMPARE(m_session->pulseAt(j, m_session->nowUs()),
                 expectedPulseUs(config, first.last()[std::size_t(j)]));

    // Play resumes with the next setpoints, and the count of underruns says it happened.
    QList<SetpointCdeg> more = ramp(20, 50).mid(10);
    QVERIFY(m_session->stream(more, 10, 0));
    const auto resumed = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return s.lastApplied == 19 && (s.flags & proto::kFlagStarved) != 0;
    });
    QVERIFY(resumed);
    QCOMPARE(resumed->underruns, uint16_t{2}); // the end of the second batch is one too
}

SPOONBOT_TEST_MAIN_CORE(TestHilMotion)
#include "tst_hilmotion.moc"
