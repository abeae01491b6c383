// Opt-in soak (label soak): at least 10 minutes of emulated motion streamed to the
// simulated robot, faster than real time on the explicit step clock, plan after plan
// between two poses. Underruns and CRC errors must stay 0; the figures are printed.

#include "simbench.h"

#include "common/testmain.h"
#include "trajectory/planner.h"

#include <QElapsedTimer>
#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::link;
using spoonbot::test::SimBench;

class TestLinkSoak : public QObject
{
    Q_OBJECT

private slots:
    void tenMinutesOfMotionWithoutUnderrunsOrCrcErrors()
    {
        constexpr double kSoakS = 600.0;   //!< [s] emulated motion
        constexpr double kLegS = 60.0;     //!< [s] one plan
        SimBench bench;
        QVERIFY(bench.connect());
        JointVector away;
        away << 30.0, 130.0, 40.0, -30.0, -20.0;
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        PlanSummary total;
        QElapsedTimer wall;
        wall.start();
        const std::uint32_t startMs = bench.robot->nowMs();
        for (int leg = 0; leg * kLegS < kSoakS; ++leg) {
            TrajectoryInput input;
            input.startDeg = leg % 2 == 0 ? bench.model.homeDeg : away;
            input.goalDeg = leg % 2 == 0 ? away : bench.model.homeDeg;
            input.profile = *parseProfile(leg % 3 == 0 ? "septic" : "cycloidal");
            input.durationS = kLegS;
            input.limits = bench.model.limits;
            QVERIFY(bench.link.execute(toExecutablePlan(*planTrajectory(input))).ok());
            QVERIFY(bench.runUntil([&] { return finished.count() == leg + 1; }, int(kLegS * 1000) + 3000));
            const auto s = finished.last().first().value<PlanSummary>();
            total.durationS += s.durationS;
            total.setpoints += s.setpoints;
            total.planUnderruns += s.planUnderruns;
            total.crcErrors += s.crcErrors;
            total.naks += s.naks;
            total.replyTimeouts += s.replyTimeouts;
            total.maxTrackingErrorDeg = std::max(total.maxTrackingErrorDeg, s.maxTrackingErrorDeg);
            bench.run(200);
        }
        const Telemetry t = bench.link.lastTelemetry();
        qInfo("soak: %.0f s of motion (%u ms emulated) in %.1f s wall; %d setpoints; underruns %d; crc errors %d "
              "(firmware rx crc %d, host rx crc %d); naks %d; reply timeouts %d; max tracking error %.3f deg; "
              "peak in-flight %d of %d bytes",
              total.durationS, bench.robot->nowMs() - startMs, wall.elapsed() / 1000.0, total.setpoints,
              total.planUnderruns, total.crcErrors, t.fwRxCrcErrors, bench.link.counters().rxCrcErrors, total.naks,
              total.replyTimeouts, total.maxTrackingErrorDeg, bench.link.peakInFlightBytes(),
              bench.link.info().bufferBytes);
        QVERIFY(total.durationS >= kSoakS);
        QCOMPARE(total.planUnderruns, 0);
        QCOMPARE(total.crcErrors, 0);
        QCOMPARE(total.naks, 0);
        QVERIFY(t.fault == proto::Code::Ok);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestLinkSoak)
#include "tst_linksoak.moc"
