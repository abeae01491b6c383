#include "common/testmain.h"
#include "trajectory/metrics.h"
#include "trajectory/planner.h"
#include "trajectorytestsupport.h"

#include <QtTest/QTest>

#include <cmath>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

TrajectoryMetrics paperMetrics(const char *profile)
{
    return computeMetrics(*planTrajectory(paperInput(*parseProfile(profile))));
}

//! "q@t" of every violation of joint 5, e.g. "acceleration~6", "~" marking unbounded.
QStringList jointFiveViolations(const TrajectoryMetrics &m)
{
    QStringList out;
    for (const LimitViolation &v : m.violations) {
        if (v.joint == kPaperJoint)
            out << QString("%1%2%3").arg(quantityName(v.quantity)).arg(v.unbounded ? "~" : "@").arg(v.tS);
    }
    return out;
}

} // namespace

class TestTrajectoryMetrics : public QObject
{
    Q_OBJECT

private slots:
    // Steps in a lower derivative at the ends make a rate unbounded; say so, with where.
    void unboundedRatesAreListed_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<QStringList>("expected");
        QTest::newRow("linear: velocity steps at 0") << "linear" << QStringList{"acceleration~0", "jerk~0"};
        QTest::newRow("parabolic: accel steps at 0, velocity at T") << "parabolic" << QStringList{"acceleration~6", "jerk~0"};
        QTest::newRow("cubic: accel steps at 0") << "cubic" << QStringList{"jerk~0"};
        QTest::newRow("lspb: accel steps at 0") << "lspb" << QStringList{"jerk~0"};
        QTest::newRow("quintic") << "quintic" << QStringList{};
        QTest::newRow("septic") << "septic" << QStringList{};
        QTest::newRow("cycloidal") << "cycloidal" << QStringList{};
        QTest::newRow("scurve") << "scurve" << QStringList{};
    }
    void unboundedRatesAreListed()
    {
        QFETCH(QString, profile);
        QFETCH(QStringList, expected);
        QCOMPARE(jointFiveViolations(paperMetrics(profile.toLatin1().constData())), expected);
    }

    void rateAboveLimitIsListedWithValueAndTime()
    {
        TrajectoryInput in = paperInput(*parseProfile("septic"));
        in.limits[kPaperJoint].maxVelocityDegS = 30.0;
        const TrajectoryMetrics m = computeMetrics(*planTrajectory(in));
        QCOMPARE(m.violations.size(), std::size_t(1));
        const LimitViolation &v = m.violations.front();
        QCOMPARE(v.joint, kPaperJoint);
        QCOMPARE(v.quantity, Quantity::Velocity);
        QVERIFY(std::abs(v.value - 2.1875 * kPaperDeltaDeg / 6.0) < 1e-9);
        QVERIFY(std::abs(v.tS - 3.0) < 1e-6);
        QCOMPARE(v.limit, 30.0);
        QCOMPARE(QString::fromStdString(v.toString()), QString("velocity of joint 5 is 37.0052 deg/s at t = 3 s; limit is 30 deg/s"));
    }

    // A cubic leaving at 40 deg/s towards a limit 1 deg away overshoots it between the ends.
    void positionOvershootIsListed()
    {
        TrajectoryInput in = paperInput(*parseProfile("cubic"));
        in.startDeg[0] = 9.0;
        in.goalDeg[0] = 9.0;
        in.limits[0].minDeg = -10.0;
        in.limits[0].maxDeg = 10.0;
        in.boundary.v0[0] = 40.0;
        in.durationS = 1.0;
        const TrajectoryMetrics m = computeMetrics(*planTrajectory(in));
        // q = 9 + 40 t - 80 t^2 + 40 t^3 peaks at t = 1/3: 9 + 160/27.
        const Peak &high = m.joints[0].highestPosition;
        QVERIFY(std::abs(high.value - (9.0 + 160.0 / 27.0)) < 1e-9);
        QVERIFY(std::abs(high.tS - 1.0 / 3.0) < 1e-6);
        QVERIFY(!m.violations.empty());
        const LimitViolation &v = m.violations.front();
        QCOMPARE(v.quantity, Quantity::Position);
        QCOMPARE(v.limit, 10.0);
        QVERIFY(v.toString().find("position of joint 1 is 14.9259 deg") == 0);
    }

    void startMiddleEndValues_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<double>("middleQ");
        QTest::addColumn<double>("middleV");
        QTest::addColumn<double>("endV");
        QTest::newRow("septic") << "septic" << -50.25 << 2.1875 * kPaperDeltaDeg / 6.0 << 0.0;
        QTest::newRow("parabolic") << "parabolic" << -101.0 + kPaperDeltaDeg / 4.0 << kPaperDeltaDeg / 6.0 << 2 * kPaperDeltaDeg / 6.0;
        QTest::newRow("cycloidal") << "cycloidal" << -50.25 << 2 * kPaperDeltaDeg / 6.0 << 0.0;
    }
    void startMiddleEndValues()
    {
        QFETCH(QString, profile);
        QFETCH(double, middleQ);
        QFETCH(double, middleV);
        QFETCH(double, endV);
        const JointMetrics j = paperMetrics(profile.toLatin1().constData()).joints[kPaperJoint];
        QCOMPARE(j.start.qDeg, -101.0);
        QCOMPARE(j.start.vDegS, 0.0);
        QVERIFY(std::abs(j.middle.qDeg - middleQ) < 1e-9);
        QVERIFY(std::abs(j.middle.vDegS - middleV) < 1e-9);
        QVERIFY(std::abs(j.end.qDeg - 0.5) < 1e-9);
        QVERIFY(std::abs(j.end.vDegS - endV) < 1e-9);
    }

    void peaksOfShapesAreExact_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<double>("velocity");
        QTest::addColumn<double>("accel");
        QTest::addColumn<double>("jerk");
        const double d = kPaperDeltaDeg;
        QTest::newRow("cycloidal") << "cycloidal" << 2 * d / 6 << 2 * kPi * d / 36 << 4 * kPi * kPi * d / 216;
        QTest::newRow("cubic") << "cubic" << 1.5 * d / 6 << 6 * d / 36 << 12 * d / 216;
        QTest::newRow("quintic") << "quintic" << 1.875 * d / 6 << 10 / std::sqrt(3.0) * d / 36 << 60 * d / 216;
    }
    void peaksOfShapesAreExact()
    {
        QFETCH(QString, profile);
        QFETCH(double, velocity);
        QFETCH(double, accel);
        QFETCH(double, jerk);
        const JointMetrics j = paperMetrics(profile.toLatin1().constData()).joints[kPaperJoint];
        QVERIFY2(std::abs(j.velocity.value / velocity - 1.0) < 1e-9, qPrintable(QString::number(j.velocity.value, 'g', 15)));
        QVERIFY2(std::abs(j.acceleration.value / accel - 1.0) < 1e-9, qPrintable(QString::number(j.acceleration.value, 'g', 15)));
        QVERIFY2(std::abs(j.jerk.value / jerk - 1.0) < 1e-9, qPrintable(QString::number(j.jerk.value, 'g', 15)));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestTrajectoryMetrics)
#include "tst_trajectorymetrics.moc"
