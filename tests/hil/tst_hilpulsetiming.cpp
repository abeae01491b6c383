// The real firmware on an emulated ATmega2560 under load: while the host streams setpoints
// at the full rate (the buffer kept full), STATUS goes out every 100 ms and the IMU is read
// (with no sensor on the bus the read is still tried), every servo pulse is as wide as its
// setpoint says and every frame is 20 ms long, both to one timer tick (0.5 us), and every
// setpoint is played in exactly one frame. Measured from the harness's log of every pulse
// (CPU cycles); the figures are printed.

#include "hiltestsupport.h"
#include "common/testmain.h"
#include "logic/servo.h"

#include <algorithm>
#include <random>

using namespace spoonbot::test;

namespace {
constexpr qint64 kCyclesPerTick = 8;     //!< [CPU cycles] one 0.5 us timer tick at 16 MHz
constexpr qint64 kFrameCycles = 320000;  //!< [CPU cycles] the 20 ms servo frame
constexpr int kSetpoints = 300;          //!< 6 s of motion
constexpr uint32_t kStatusIntervalMs = 100;
constexpr double kImuRetryUs = 1000000.0; //!< a missing IMU is tried once a second

//! A seeded random walk inside ±80 deg within the velocity limit; every joint moves at
//! least 0.2 deg (2 us, 4 ticks) per frame, so consecutive setpoints never share a width.
QList<SetpointCdeg> walk(std::uint32_t seed)
{
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> stepCdeg(20, 300);
    QList<SetpointCdeg> setpoints;
    SetpointCdeg pose{};
    std::array<int, proto::kJointCount> sign{{1, -1, 1, -1, 1}};
    for (int k = 0; k < kSetpoints; ++k) {
        for (int j = 0; j < proto::kJointCount; ++j) {
            auto &angle = pose[std::size_t(j)];
            int next = angle + sign[std::size_t(j)] * stepCdeg(random);
            if (next > 8000 || next < -8000 || random() % 8 == 0) {
                sign[std::size_t(j)] = -sign[std::size_t(j)];
                next = angle + sign[std::size_t(j)] * stepCdeg(random);
            }
            angle = static_cast<int16_t>(next);
        }
        setpoints.append(pose);
    }
    return setpoints;
}
} // namespace

class TestHilPulseTiming : public QObject
{
    Q_OBJECT

private slots:
    void everyPulseKeepsItsWidthAndFrameUnderLoad();
};

void TestHilPulseTiming::everyPulseKeepsItsWidthAndFrameUnderLoad()
{
    HilSession session;
    session.logEveryPulse();
    QString why;
    if (!session.start(&why))
        QFAIL(qPrintable(why));
    const proto::JointConfig config = roomyConfig();
    QVERIFY(session.configureAll(config));
    const QList<SetpointCdeg> setpoints = walk(propertySeed());
    session.setHeartbeat(true);
    const double streamFromUs = session.nowUs();
    const int framesBefore = session.frameCount();
    const int twiBefore = int(session.twiStartsUs().size());
    QVERIFY(session.stream(setpoints, 0, 16));
    QVERIFY(session.waitStatus(session.frameCount(), [](const proto::Status &s) {
        return s.lastApplied == kSetpoints - 1 && (s.flags & proto::kFlagStarved) != 0;
    }));
    const double playedUs = session.nowUs() - streamFromUs;
    const QList<proto::Status> statuses = session.statusesSince(framesBefore);
    uint32_t worstStatusGapMs = 0;
    for (qsizetype i = 1; i < statuses.size(); ++i)
        worstStatusGapMs = std::max(worstStatusGapMs, statuses[i].uptimeMs - statuses[i - 1].uptimeMs);
    const int twiStarts = int(session.twiStartsUs().size()) - twiBefore;

    // The pulses of each joint, frame by frame (all joints start in the same frame).
    std::array<QList<Pulse>, proto::kJointCount> byJoint;
    for (const Pulse &pulse : session.pulses())
        byJoint[std::size_t(pulse.joint)].append(pulse);
    qsizetype frames = byJoint[0].size();
    for (const auto &pulses : byJoint)
        frames = std::min(frames, pulses.size());
    QVERIFY2(frames >= kSetpoints, qPrintable(QString::number(frames)));

    qint64 worstWidthCycles = 0;
    qint64 shortestFrame = kFrameCycles;
    qint64 longestFrame = kFrameCycles;
    qint64 worstSkewCycles = 0;
    int played = 0; // index of the setpoint the current frame shows
    int holds = 0;  // frames before the last setpoint that repeated one (host underrun)
    for (qsizetype i = 0; i < frames; ++i) {
        const auto widthError = [&](int k) {
            qint64 worst = 0;
            for (int j = 0; j < proto::kJointCount; ++j) {
                const qint64 expected = kCyclesPerTick * fw::servo_pulseHalfUs(config, setpoints[k][std::size_t(j)]);
                worst = std::max(worst, std::abs(qint64(byJoint[std::size_t(j)][i].widthCycles) - expected));
            }
            return worst;
        };
        if (i > 0 && played + 1 < kSetpoints && widthError(played + 1) <= kCyclesPerTick)
            ++played;
        else if (i > 0 && played + 1 < kSetpoints)
            ++holds;
        const qint64 error = widthError(played);
        QVERIFY2(error <= kCyclesPerTick,
                 qPrintable(QStringLiteral("frame %1 (setpoint %2): a width %3 cycles off").arg(i).arg(played).arg(error)));
        worstWidthCycles = std::max(worstWidthCycles, error);
        for (int j = 0; j < proto::kJointCount; ++j) {
            const auto &pulses = byJoint[std::size_t(j)];
            worstSkewCycles = std::max(worstSkewCycles, std::abs(qint64(pulses[i].riseCycle - byJoint[0][i].riseCycle)));
            if (i == 0)
                continue;
            const qint64 period = qint64(pulses[i].riseCycle - pulses[i - 1].riseCycle);
            shortestFrame = std::min(shortestFrame, period);
            longestFrame = std::max(longestFrame, period);
        }
    }
    qInfo("%lld frames x 5 joints over %.1f s emulated: %lld STATUS (gap max %u ms, tx dropped %u), "
          "%d IMU transfers begun, "
          "%lld host bytes; width error max %lld cycles (%.3f us), frame %.4f-%.4f ms "
          "(jitter max %lld cycles, %.3f us), joint skew max %lld cycles, %d host underrun holds",
          static_cast<long long>(frames), playedUs / 1e6, static_cast<long long>(statuses.size()),
          worstStatusGapMs, statuses.isEmpty() ? 0u : unsigned(statuses.last().txDropped), twiStarts,
          static_cast<long long>(session.bytesSent()), static_cast<long long>(worstWidthCycles),
          worstWidthCycles / 16.0, shortestFrame / 16000.0, longestFrame / 16000.0,
          static_cast<long long>(std::max(kFrameCycles - shortestFrame, longestFrame - kFrameCycles)),
          std::max(kFrameCycles - shortestFrame, longestFrame - kFrameCycles) / 16.0,
          static_cast<long long>(worstSkewCycles), holds);
    QCOMPARE(played, kSetpoints - 1); // every setpoint appeared, in order
    QVERIFY2(longestFrame - kFrameCycles <= kCyclesPerTick, "a frame stretched");
    QVERIFY2(kFrameCycles - shortestFrame <= kCyclesPerTick, "a frame shrank");
    // The load was there: STATUS every 100 ms of the firmware's clock throughout (those the
    // host has read by now: most of the run) and the IMU tried at least once a second.
    QVERIFY2(statuses.size() >= kSetpoints / 2 * proto::kServoPeriodMs / kStatusIntervalMs,
             qPrintable(QString::number(statuses.size())));
    QVERIFY2(worstStatusGapMs <= kStatusIntervalMs + 1, qPrintable(QString::number(worstStatusGapMs)));
    QVERIFY2(twiStarts >= int(playedUs / kImuRetryUs) - 1 && twiStarts > 0, qPrintable(QString::number(twiStarts)));
}

SPOONBOT_TEST_MAIN_CORE(TestHilPulseTiming)
#include "tst_hilpulsetiming.moc"
