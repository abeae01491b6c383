// The robot link end to end through QSerialPort against the real firmware on the emulated
// Mega (spoonbot-sim, emulatorprocess.h): a plan executed, a cut cable held by the firmware
// within its host timeout (from the harness's pulse log), and the emulator vanishing → one
// disconnect.

#include "emulatorprocess.h"
#include "common/plannedmove.h"
#include "common/testmain.h"
#include "core/link/faultytransport.h"

#include "kinematics/fksolverdh.h"
#include "link/robotlink.h"
#include "link/serialtransport.h"
#include "robot/robotconfig.h"
#include "session/telemetryrecorder.h"

#include <QElapsedTimer>
#include <QSignalSpy>

#include <cmath>

using namespace spoonbot;
using namespace spoonbot::link;
using spoonbot::test::plannedMove;
using Emulator = spoonbot::test::EmulatorProcess;

namespace {

constexpr int kWaitMs = 60000; //!< [ms] wall; the emulator may run slower than real time

JointVector target()
{
    JointVector q;
    q << 60.0, 110.0, 25.0, -15.0, -60.0;
    return q;
}

} // namespace

class TestLinkHil : public QObject
{
    Q_OBJECT

private slots:
    void executesAPlanThroughTheEmulatedMega()
    {
        Emulator emulator;
        QVERIFY(emulator.ready());
        const RobotModel model = defaultRobotModel();
        RobotLink link([](const QString &name) { return std::make_unique<SerialTransport>(name); });
        QSignalSpy finished(&link, &RobotLink::finished);
        session::TelemetryRecorder recorder(link); // what Engineering's measured-vs-planned shows
        QVector<MeasuredSample> measured;
        connect(&recorder, &session::TelemetryRecorder::recorded, this,
                [&](const QVector<MeasuredSample> &samples) { measured = samples; });
        link.connectTo(emulator.path(), model);
        QVERIFY(QTest::qWaitFor([&] { return link.state() == LinkState::Ready; }, kWaitMs));
        QVERIFY(link.execute(plannedMove(model, model.homeDeg, target(), 2.0)).ok());
        recorder.recordNextPlan();
        QVERIFY(QTest::qWaitFor([&] { return finished.count() == 1 && !measured.isEmpty(); }, kWaitMs));
        checkImuAgainstThePose(model, measured);
        const auto summary = finished.first().first().value<PlanSummary>();
        qInfo("emulator: %d setpoints, underruns %d, crc errors %d, naks %d, timeouts %d, max tracking %.3f deg",
              summary.setpoints, summary.planUnderruns, summary.crcErrors, summary.naks, summary.replyTimeouts,
              summary.maxTrackingErrorDeg);
        QCOMPARE(summary.planUnderruns, 0);
        QCOMPARE(summary.crcErrors, 0);
        QCOMPARE(summary.maxTrackingErrorDeg, 0.0);
        hilWait(300);
        for (int j = 0; j < kJointCount; ++j) {
            const ServoCalibration &servo = model.calibration[static_cast<std::size_t>(j)];
            const double expectedUs = servo.zeroPulseUs + servo.direction * servo.usPerDeg * target()[j];
            QVERIFY2(std::abs(emulator.pulseUs(j) - expectedUs) <= 0.5,
                     qPrintable(QStringLiteral("joint %1: %2 us, expected %3 us").arg(j + 1).arg(emulator.pulseUs(j)).arg(expectedUs)));
        }
    }

    void aCutCableMidMotionIsHeldByTheFirmwareWithin300Ms()
    {
        Emulator emulator;
        QVERIFY(emulator.ready());
        const RobotModel model = defaultRobotModel();
        spoonbot::test::FaultyTransport *cable = nullptr;
        QElapsedTimer wall;
        wall.start();
        RobotLink link([&](const QString &name) {
            auto faulty = std::make_unique<spoonbot::test::FaultyTransport>(
                std::make_unique<SerialTransport>(name), [&] { return wall.elapsed(); }, 1u);
            cable = faulty.get();
            return faulty;
        });
        link.connectTo(emulator.path(), model);
        QVERIFY(QTest::qWaitFor([&] { return link.state() == LinkState::Ready; }, kWaitMs));
        QVERIFY(link.execute(plannedMove(model, model.homeDeg, target(), 4.0)).ok());
        QVERIFY(QTest::qWaitFor([&] { return link.state() == LinkState::Running; }, kWaitMs));
        hilWait(1000);
        cable->sever();
        hilWait(2000);
        const double holdMs = (emulator.lastPwmChangeUs() - emulator.lastRxUs()) / 1000.0;
        qInfo("emulator: last host byte -> last pulse change %.1f ms emulated", holdMs);
        QVERIFY(emulator.lastRxUs() > 0.0);
        // Held from the first tick at or after 300 ms of silence, counted from the last byte's
        // receive interrupt; the tick before it is emitted one frame later; 2 ms for the
        // firmware's 1 ms clock.
        QVERIFY2(holdMs <= 300.0 + 20.0 + 2.0, qPrintable(QString::number(holdMs)));
    }

    void theEmulatorVanishingIsOneDisconnectWithoutSpinning()
    {
        Emulator emulator;
        QVERIFY(emulator.ready());
        RobotLink link([](const QString &name) { return std::make_unique<SerialTransport>(name); });
        link.connectTo(emulator.path(), defaultRobotModel());
        QVERIFY(QTest::qWaitFor([&] { return link.state() == LinkState::Ready; }, kWaitMs));
        QSignalSpy disconnected(&link, &RobotLink::disconnected);
        QSignalSpy errors(&link, &RobotLink::errorOccurred);
        QSignalSpy states(&link, &RobotLink::stateChanged);
        emulator.kill();
        hilWait(1500);
        QCOMPARE(disconnected.count(), 1);
        QVERIFY2(errors.count() <= 1, qPrintable(QString::number(errors.count())));
        QCOMPARE(states.count(), 1);
        QCOMPARE(link.state(), LinkState::Disconnected);
    }

private:
    static void hilWait(int ms) { QTest::qWait(ms); }

    //! The emulated MPU6050's specific force against gravity in the spoon frame of the
    //! commanded pose: within 2 m/s^2 while moving (the move's own acceleration and the
    //! servo lag), within five sigma of the sensor's noise plus 0.1 m/s^2 at rest at the end.
    static void checkImuAgainstThePose(const RobotModel &model, const QVector<MeasuredSample> &samples)
    {
        const FkSolverDh fk(model);
        QVERIFY2(samples.size() >= 15, qPrintable(QString::number(samples.size())));
        double worstMoving = 0.0, atEnd = 0.0;
        for (const MeasuredSample &s : samples) {
            const Eigen::Vector3d gravity =
                fk.jntToCart(s.setpointDeg).rotation().transpose() * Eigen::Vector3d(0.0, 0.0, kGravityMS2);
            const double error = (Eigen::Vector3d(s.accelMS2[0], s.accelMS2[1], s.accelMS2[2]) - gravity).norm();
            worstMoving = std::max(worstMoving, error);
            atEnd = error;
        }
        qInfo("emulator IMU: %lld samples, largest |measured - gravity at the pose| %.3f m/s^2, at the end %.3f m/s^2",
              static_cast<long long>(samples.size()), worstMoving, atEnd);
        QVERIFY(worstMoving <= 2.0);
        QVERIFY(atEnd <= 5.0 * 0.0063 * kGravityMS2 * std::sqrt(3.0) + 0.1);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestLinkHil)
#include "tst_link_hil.moc"
