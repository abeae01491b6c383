// TelemetryRecorder on the stepped simulated robot: one sample per STATUS in plan time, the
// last at the plan's end on the plan's goal, the IMU in m/s² (1 g at rest); a STOP discards.

#include "common/testmain.h"
#include "core/link/simbench.h"
#include "protocol/protocol.h"
#include "session/telemetryrecorder.h"
#include "trajectory/planner.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::session;

namespace {

constexpr double kDurationS = 2.0;

ExecutablePlan quinticMove(const RobotModel &model, const JointVector &from, const JointVector &to)
{
    TrajectoryInput input;
    input.startDeg = from;
    input.goalDeg = to;
    input.profile = *parseProfile("quintic");
    input.durationS = kDurationS;
    input.limits = model.limits;
    return toExecutablePlan(*planTrajectory(input), "move");
}

JointVector goalDeg() { return (JointVector() << 80.0, 100.0, 10.0, -10.0, -80.0).finished(); }

} // namespace

class TestTelemetryRecorder : public QObject
{
    Q_OBJECT

private slots:
    void imuMilliGIsMetresPerSecondSquared()
    {
        link::Telemetry t;
        t.commandedDeg << 1.0, 2.0, 3.0, 4.0, 5.0;
        t.accelMg = {0, -1000, 250};
        const MeasuredSample s = toMeasuredSample(t, 1.25);
        QCOMPARE(s.tS, 1.25);
        QCOMPARE(s.setpointDeg, t.commandedDeg);
        QCOMPARE(s.accelMS2[0], 0.0);
        QCOMPARE(s.accelMS2[1], -9.80665);
        QCOMPARE(s.accelMS2[2], 2.4516625);
        QVERIFY(!s.actualDeg.has_value());
    }

    void recordsThePlanInPlanTime()
    {
        test::SimBench bench;
        TelemetryRecorder recorder(bench.link);
        QVERIFY(bench.connect());
        QSignalSpy recorded(&recorder, &TelemetryRecorder::recorded);
        QVector<MeasuredSample> samples;
        connect(&recorder, &TelemetryRecorder::recorded, this, [&](const QVector<MeasuredSample> &s) { samples = s; });
        const ExecutablePlan plan = quinticMove(bench.model, bench.model.homeDeg, goalDeg());
        bench.run(200); // telemetry before the plan is not recorded
        QVERIFY(bench.link.execute(plan).ok());
        recorder.recordNextPlan();
        QVERIFY(bench.runUntil([&] { return recorded.count() == 1; }, 10000));
        QVERIFY(!recorder.recording());

        // One sample per STATUS (every kStatusIntervalTicks servo periods), the first and the last.
        const int statusMs = bench.link.info().servoPeriodMs * proto::kStatusIntervalTicks;
        QVERIFY2(samples.size() >= kDurationS * 1000 / statusMs, qPrintable(QString::number(samples.size())));
        for (int i = 1; i < samples.size(); ++i)
            QVERIFY(samples[i].tS > samples[i - 1].tS);
        QVERIFY(samples.front().tS < 0.2);
        QCOMPARE(samples.back().tS, kDurationS);
        QVERIFY((samples.back().setpointDeg - goalDeg()).cwiseAbs().maxCoeff() < 0.01);
        for (const MeasuredSample &s : samples) {
            // Setpoints follow the plan (fixed-point resolution, rate limits not hit).
            QVERIFY((s.setpointDeg - plan.at(s.tS).q).cwiseAbs().maxCoeff() < 0.05);
            const double g = std::hypot(s.accelMS2[0], s.accelMS2[1], s.accelMS2[2]);
            QVERIFY2(g > 7.0 && g < 12.6, qPrintable(QString::number(g)));
        }

        // Nothing more is recorded until asked again.
        QVERIFY(bench.link.execute(quinticMove(bench.model, goalDeg(), bench.model.homeDeg)).ok());
        bench.run(3000);
        QCOMPARE(recorded.count(), 1);
    }

    void stopDiscardsTheRecording()
    {
        test::SimBench bench;
        TelemetryRecorder recorder(bench.link);
        QVERIFY(bench.connect());
        QSignalSpy recorded(&recorder, &TelemetryRecorder::recorded);
        QVERIFY(bench.link.execute(quinticMove(bench.model, bench.model.homeDeg, goalDeg())).ok());
        recorder.recordNextPlan();
        bench.run(800);
        bench.link.stop();
        bench.run(500);
        QVERIFY(!recorder.recording());
        bench.link.clearFault();
        bench.run(3000);
        QCOMPARE(recorded.count(), 0);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestTelemetryRecorder)
#include "tst_telemetryrecorder.moc"
