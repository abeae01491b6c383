// The link against the simulated robot (the firmware's own controller), stepped on one
// emulated clock: handshake, execution, telemetry = plan, stop/pause/clear, rejection.

#include "simbench.h"

#include "common/plannedmove.h"
#include "common/testmain.h"

#include "link/fixedpoint.h"
#include "link/linkconstants.h"
#include "ports/portdiscovery.h"

#include <QSignalSpy>

using namespace spoonbot;
using namespace spoonbot::link;
using namespace spoonbot::ports;
using spoonbot::test::plannedMove;
using spoonbot::test::SimBench;

namespace {

JointVector awayFromHome()
{
    JointVector q;
    q << 60.0, 110.0, 25.0, -15.0, -60.0;
    return q;
}

double maxAbs(const JointVector &v)
{
    return v.cwiseAbs().maxCoeff();
}

} // namespace

class TestRobotLink : public QObject
{
    Q_OBJECT

private slots:
    void connectsToTheSimulatedRobotAndConfiguresIt()
    {
        SimBench bench;
        QSignalSpy connected(&bench.link, &RobotLink::connected);
        QVERIFY(bench.connect());
        QCOMPARE(connected.count(), 1);
        const LinkInfo info = bench.link.info();
        QCOMPARE(info.displayName, simulatedRobotName());
        QCOMPARE(info.servoPeriodMs, 20);
        QCOMPARE(info.bufferSetpoints, 64);
        QCOMPARE(info.bufferBytes, 255);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Idle);
    }

    void executesAPlanWithTelemetryEqualToThePlan_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<double>("durationS");
        QTest::newRow("quintic 2 s") << "quintic" << 2.0;
        QTest::newRow("septic 1.5 s") << "septic" << 1.5;
        QTest::newRow("lspb 3.01 s") << "lspb" << 3.01;   // end between two ticks
        QTest::newRow("scurve 2.5 s") << "scurve" << 2.5;
    }
    void executesAPlanWithTelemetryEqualToThePlan()
    {
        QFETCH(QString, profile);
        QFETCH(double, durationS);
        SimBench bench;
        QVERIFY(bench.connect());
        const ExecutablePlan plan =
            plannedMove(bench.model, bench.model.homeDeg, awayFromHome(), durationS, profile.toLatin1().constData());

        double lastProgressS = -1.0;
        int checkedStatuses = 0;
        double worstDeg = 0.0;
        QObject::connect(&bench.link, &RobotLink::progress, [&](double executedS, double totalS, const QString &phase) {
            QCOMPARE(totalS, durationS);
            QCOMPARE(phase, QStringLiteral("move"));
            QVERIFY(executedS >= lastProgressS);
            lastProgressS = executedS;
        });
        QObject::connect(&bench.link, &RobotLink::telemetry, [&](const Telemetry &t) {
            if (bench.link.state() != LinkState::Running || lastProgressS < 0.0)
                return;
            const JointVector planned = plan.at(lastProgressS).q;
            for (int j = 0; j < kJointCount; ++j)
                worstDeg = std::max(worstDeg, std::abs(t.commandedDeg[j] - fromCdeg(toCdeg(planned[j]))));
            ++checkedStatuses;
        });
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        QSignalSpy started(&bench.link, &RobotLink::started);
        QVERIFY(bench.link.execute(plan).ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, int(durationS * 1000) + 2000));

        QCOMPARE(started.count(), 1);
        QCOMPARE(lastProgressS, durationS);
        QVERIFY2(checkedStatuses >= int(durationS * 10) - 3, qPrintable(QString::number(checkedStatuses)));
        QCOMPARE(worstDeg, 0.0); // exactly the plan, to the 0.01 deg of the wire
        const auto summary = finished.first().first().value<PlanSummary>();
        QCOMPARE(summary.planUnderruns, 0);
        QCOMPARE(summary.crcErrors, 0);
        QCOMPARE(summary.maxTrackingErrorDeg, 0.0);
        QVERIFY(maxAbs(bench.robot->commandedDeg() - awayFromHome()) < 0.006);
        // Flow control: never more bytes in flight than the firmware's receive window.
        QVERIFY(bench.link.peakInFlightBytes() <= bench.link.info().bufferBytes);
        QVERIFY(bench.robot->peakRxBacklogBytes() <= 255u);
        bench.run(300);
        QCOMPARE(bench.link.state(), LinkState::Ready);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Idle);
        // The servo horns lag but arrive.
        QVERIFY(maxAbs(bench.robot->actualDeg() - awayFromHome()) < 0.05);
    }

    void stopMidMotionHoldsAndStaysLatchedUntilClear()
    {
        SimBench bench;
        QVERIFY(bench.connect());
        QSignalSpy stopped(&bench.link, &RobotLink::stopped);
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        const ExecutablePlan plan = plannedMove(bench.model, bench.model.homeDeg, awayFromHome(), 3.0);
        QVERIFY(bench.link.execute(plan).ok());
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Running; }, 2000));
        bench.run(1000);

        const std::uint32_t requestMs = bench.robot->nowMs();
        bench.link.stop();
        QVERIFY(bench.runUntil([&] { return bench.robot->firmwareState() == proto::State::Stopped; }, 200));
        const std::uint32_t latencyMs = bench.robot->nowMs() - requestMs;
        qInfo("stop latency (request -> firmware holds): %u ms emulated", latencyMs);
        QVERIFY(latencyMs <= 40); // at most the bytes already on the wire, then one frame

        const JointVector held = bench.robot->commandedDeg();
        QVERIFY(maxAbs(held - bench.model.homeDeg) > 1.0); // it was moving
        bench.run(2000);
        QCOMPARE(bench.robot->commandedDeg(), held);
        QCOMPARE(stopped.count(), 1);
        QCOMPARE(finished.count(), 0);
        QCOMPARE(bench.link.state(), LinkState::Stopped);
        QVERIFY(!bench.link.execute(plan).ok()); // latched

        bench.link.clearFault();
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Ready; }, 500));
        QCOMPARE(bench.robot->commandedDeg(), held);
        // Going on from where it holds works.
        QVERIFY(bench.link.execute(plannedMove(bench.model, held, awayFromHome(), 1.0)).ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, 3000));
    }

    void pauseHoldsAndResumeFinishes()
    {
        SimBench bench;
        QVERIFY(bench.connect());
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        QVERIFY(bench.link.execute(plannedMove(bench.model, bench.model.homeDeg, awayFromHome(), 2.0, "cubic")).ok());
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Running; }, 2000));
        bench.run(700);
        bench.link.pause();
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Paused; }, 200));
        const JointVector held = bench.robot->commandedDeg();
        bench.run(1500); // longer than the host timeout: heartbeats keep it alive
        QCOMPARE(bench.robot->commandedDeg(), held);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Paused);
        bench.link.resume();
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, 3000));
        QCOMPARE(finished.first().first().value<PlanSummary>().planUnderruns, 0);
    }

    void refusesAPlanThatViolatesTheLimits_data()
    {
        QTest::addColumn<int>("joint");
        QTest::addColumn<double>("goalDeg");
        QTest::addColumn<double>("durationS");
        QTest::addColumn<QString>("reason");
        QTest::newRow("joint 3 past 90 deg") << 2 << 95.0 << 2.0 << "joint 3 at t = 1.9 s: position 90.25 deg is outside -90..90 deg";
        QTest::newRow("joint 5 past -135 deg") << 4 << -140.0 << 2.0 << "outside -135..45 deg";
        QTest::newRow("joint 2 too fast") << 1 << 170.0 << 0.1 << "velocity 800 deg/s exceeds the limit 461.5 deg/s";
    }
    void refusesAPlanThatViolatesTheLimits()
    {
        QFETCH(int, joint);
        QFETCH(double, goalDeg);
        QFETCH(double, durationS);
        QFETCH(QString, reason);
        SimBench bench;
        QVERIFY(bench.connect());
        // A linear ramp, built by hand: the planner itself would refuse the goal.
        const JointVector start = bench.model.homeDeg;
        ExecutablePlan plan;
        plan.durationS = durationS;
        plan.at = [=](double tS) {
            JointState s;
            s.q = start;
            s.q[joint] += (goalDeg - start[joint]) * tS / durationS;
            return s;
        };
        QSignalSpy errors(&bench.link, &RobotLink::errorOccurred);
        const VoidResult status = bench.link.execute(plan);
        QVERIFY(!status.ok());
        QVERIFY(status.error().code == ErrorCode::JointLimit);
        QCOMPARE(status.error().joint, joint);
        QVERIFY2(QString::fromStdString(status.error().message).contains(reason), status.error().message.c_str());
        QCOMPARE(errors.count(), 1);
        QCOMPARE(errors.first().first().value<LinkError>().kind, LinkErrorKind::PlanRejected);
        bench.run(500);
        QCOMPARE(bench.link.state(), LinkState::Ready);
        QVERIFY(!bench.robot->servosPowered()); // nothing reached the robot
    }

    void refusesAPlanThatDoesNotStartWhereTheArmHolds_data()
    {
        QTest::addColumn<double>("joint1OffsetDeg");
        QTest::newRow("30 deg above the arm (home)") << 30.0;
        QTest::newRow("5 deg below the arm") << -5.0;
    }
    void refusesAPlanThatDoesNotStartWhereTheArmHolds()
    {
        QFETCH(double, joint1OffsetDeg);
        SimBench bench;
        QVERIFY(bench.connect());
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        QVERIFY(bench.link.execute(plannedMove(bench.model, bench.model.homeDeg, awayFromHome(), 1.0)).ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, 3000));
        bench.run(200); // a STATUS reports the powered servos
        JointVector start = awayFromHome();
        start[0] += joint1OffsetDeg;
        const VoidResult status = bench.link.execute(plannedMove(bench.model, start, awayFromHome(), 1.0));
        QVERIFY(!status.ok());
        QVERIFY(status.error().code == ErrorCode::Infeasible);
        QCOMPARE(status.error().joint, 0);
        QVERIFY2(QString::fromStdString(status.error().message).contains("a plan must start within 0.5 deg"),
                 status.error().message.c_str());
    }

    void disconnectMidMotionHoldsAndAReconnectStartsClean()
    {
        SimBench bench;
        QVERIFY(bench.connect());
        QSignalSpy disconnected(&bench.link, &RobotLink::disconnected);
        QVERIFY(bench.link.execute(plannedMove(bench.model, bench.model.homeDeg, awayFromHome(), 3.0)).ok());
        bench.run(1500);
        bench.link.disconnectFrom();
        QCOMPARE(disconnected.count(), 1);
        QCOMPARE(bench.link.state(), LinkState::Disconnected);
        bench.run(100);
        const JointVector held = bench.robot->commandedDeg();
        bench.run(1000);
        QCOMPARE(bench.robot->commandedDeg(), held);
        QCOMPARE(disconnected.count(), 1);

        QVERIFY(bench.connect()); // the board resets on open, as a Mega does
        QCOMPARE(bench.robot->firmwareState(), proto::State::Idle);
        QSignalSpy finished(&bench.link, &RobotLink::finished);
        QVERIFY(bench.link.execute(plannedMove(bench.model, bench.robot->actualDeg(), awayFromHome(), 2.0)).ok());
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, 4000));
    }

    void theImuReadsGravityAtRest()
    {
        SimBench bench;
        QVERIFY(bench.connect());
        bench.run(300);
        const Telemetry t = bench.link.lastTelemetry();
        QVERIFY(t.imuOk);
        const double magnitude = std::hypot(t.accelMg[0], t.accelMg[1], t.accelMg[2]);
        QVERIFY2(std::abs(magnitude - 1000.0) <= 2.0, qPrintable(QString::number(magnitude)));
    }

    void anArduinoIsRecognisedByItsUsbIds_data()
    {
        QTest::addColumn<int>("vendor");
        QTest::addColumn<int>("product");
        QTest::addColumn<bool>("arduino");
        QTest::newRow("Mega 2560 R3") << 0x2341 << 0x0042 << true;
        QTest::newRow("Mega 2560 rev 1") << 0x2341 << 0x0010 << true;
        QTest::newRow("Mega ADK") << 0x2341 << 0x0242 << true;
        QTest::newRow("arduino.org Mega") << 0x2A03 << 0x0042 << true;
        QTest::newRow("CH340 clone") << 0x1A86 << 0x7523 << true;
        QTest::newRow("Uno") << 0x2341 << 0x0043 << false;
        QTest::newRow("FTDI") << 0x0403 << 0x6001 << false;
    }
    void anArduinoIsRecognisedByItsUsbIds()
    {
        QFETCH(int, vendor);
        QFETCH(int, product);
        QFETCH(bool, arduino);
        QCOMPARE(isLikelyArduino(quint16(vendor), quint16(product)), arduino);
    }

    void theSimulatedRobotIsAlwaysOffered()
    {
        const QList<PortEntry> ports = discoverPorts();
        const auto sim = std::find_if(ports.begin(), ports.end(), [](const PortEntry &p) { return p.simulated; });
        QVERIFY(sim != ports.end());
        QCOMPARE(sim->portName, QStringLiteral("sim"));
        QCOMPARE(sim->displayName, simulatedRobotName());
        // Arduinos come first; with none, the simulated robot is the default.
        const bool anyArduino = std::any_of(ports.begin(), ports.end(), [](const PortEntry &p) { return p.likelyArduino; });
        QCOMPARE(defaultPortName() == QStringLiteral("sim"), !anyArduino);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestRobotLink)
#include "tst_robotlink.moc"
