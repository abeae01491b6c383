// The one gate every motion passes (link/motiongate.h): each way a plan can be wrong is
// refused with the joint, the quantity, the value, the limit and the unit; a plan within
// every limit passes with one setpoint per servo tick.

#include "common/testmain.h"

#include "link/motiongate.h"
#include "robot/robotconfig.h"

#include <QtTest/QtTest>

#include <cmath>
#include <limits>

using namespace spoonbot;

namespace {

constexpr double kPeriodS = 0.02;

//! Minimum-jerk rest-to-rest move of `deltaDeg` on `joint` from `startDeg` in `durationS`:
//! peak velocity 1.875·Δ/T, acceleration 5.774·Δ/T², jerk 60·Δ/T³ (at t = 0).
ExecutablePlan quinticMove(const JointVector &startDeg, int joint, double deltaDeg, double durationS)
{
    ExecutablePlan plan;
    plan.durationS = durationS;
    plan.at = [=](double tS) {
        const double s = std::clamp(tS / durationS, 0.0, 1.0);
        JointState state;
        state.q = startDeg;
        state.q[joint] += deltaDeg * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
        return state;
    };
    return plan;
}

//! From rest at `startDeg`, joint `joint` accelerates at `accelDegS2` until the end: it ends moving.
ExecutablePlan endsMoving(const JointVector &startDeg, int joint, double accelDegS2, double durationS)
{
    ExecutablePlan plan;
    plan.durationS = durationS;
    plan.at = [=](double tS) {
        JointState state;
        state.q = startDeg;
        state.q[joint] += 0.5 * accelDegS2 * tS * tS;
        return state;
    };
    return plan;
}

MotionGate gateAt(const JointVector &holdingDeg)
{
    MotionGate gate;
    gate.periodS = kPeriodS;
    gate.limits = defaultRobotModel().limits;
    gate.holdingDeg = holdingDeg;
    return gate;
}

JointVector home() { return defaultRobotModel().homeDeg; }

//! A reason matched as it is written.
QString literal(const char *text) { return QRegularExpression::escape(QLatin1String(text)); }

JointVector homeWith(int joint, double deg)
{
    JointVector q = home();
    q[joint] = deg;
    return q;
}

} // namespace

Q_DECLARE_METATYPE(spoonbot::ExecutablePlan)
Q_DECLARE_METATYPE(spoonbot::MotionGate)

class TestMotionGate : public QObject
{
    Q_OBJECT

private slots:
    void refuses_data()
    {
        QTest::addColumn<ExecutablePlan>("plan");
        QTest::addColumn<MotionGate>("gate");
        QTest::addColumn<int>("joint");     // 0-based; -1 = the whole plan
        QTest::addColumn<QString>("reason"); // a regular expression

        const MotionGate atHome = gateAt(home());
        QTest::newRow("shorter than a servo period") << quinticMove(home(), 1, 20.0, 1e-12) << atHome << -1
                                                     << literal("the plan takes 1e-12 s; a plan must last at least one servo period (0.02 s)");
        QTest::newRow("zero duration") << quinticMove(home(), 1, 20.0, 0.0) << atHome << -1 << literal("takes 0 s");
        QTest::newRow("NaN duration") << quinticMove(home(), 1, 20.0, std::nan("")) << atHome << -1 << literal("takes nan s");
        QTest::newRow("ends moving at 30 deg/s") << endsMoving(home(), 1, 30.0, 1.0) << atHome << 1
                                                 << literal("after the last setpoint, where the arm stops: jerk");
        // The paper's Table VII move starts joint 5 at -101 deg; the arm held at -90 deg.
        QTest::newRow("starts away from the arm") << quinticMove(homeWith(4, -101.0), 4, 101.5, 6.0)
                                                  << gateAt(homeWith(4, -90.0)) << 4
                                                  << literal("joint 5 starts at -101 deg but the arm holds -90 deg; a plan "
                                                     "must start within 0.5 deg of where the arm is");
        QTest::newRow("first step from the holding pose") << quinticMove(home(), 2, 10.0, 2.0)
                                                          << gateAt(homeWith(2, home()[2] + 0.3)) << 2
                                                          << literal("in its first step from rest: jerk");
        QTest::newRow("outside the joint range") << quinticMove(homeWith(3, 80.0), 3, 20.0, 2.0) << gateAt(homeWith(3, 80.0))
                                                 << 3 << literal("deg is outside -90..90 deg");
        QTest::newRow("not a number") << quinticMove(homeWith(0, std::nan("")), 0, 1.0, 1.0) << atHome << 0
                                      << literal("the position is not a number");
        MotionGate wide = atHome;
        wide.limits[3].minDeg = -1000.0;
        wide.limits[3].maxDeg = 1000.0;
        wide.holdingDeg.reset();
        QTest::newRow("not representable on the wire") << quinticMove(homeWith(3, 300.0), 3, 60.0, 3.0) << wide << 3
                                                       << literal("is outside -1000..1000 deg");
        MotionGate small = atHome;
        small.maxSetpoints = 10;
        QTest::newRow("too many setpoints") << quinticMove(home(), 0, 5.0, 1.0) << small << -1
                                            << literal("has 51 setpoints; one stream holds at most 10");

        // Every joint, every rate: 30 deg in 1 s peaks at 56.25 deg/s, 173.2 deg/s^2, 1800 deg/s^3.
        const struct { const char *name; const char *unit; double JointLimits::*limit; double peak; } rates[] = {
            {"velocity", "deg/s", &JointLimits::maxVelocityDegS, 56.25},
            {"acceleration", "deg/s^2", &JointLimits::maxAccelDegS2, 173.2},
            {"jerk", "deg/s^3", &JointLimits::maxJerkDegS3, 1800.0},
        };
        for (int j = 0; j < kJointCount; ++j) {
            const double startDeg = j == 1 ? 60.0 : 10.0; // inside every range with 30 deg to go
            for (const auto &rate : rates) {
                MotionGate tight = gateAt(homeWith(j, startDeg));
                tight.limits[static_cast<std::size_t>(j)].*rate.limit = rate.peak / 2.0;
                const QString unit = QLatin1String(rate.unit);
                QTest::addRow("joint %d %s", j + 1, rate.name)
                    << quinticMove(homeWith(j, startDeg), j, 30.0, 1.0) << tight << j
                    << QStringLiteral("^joint %1 .*: %2 [0-9.]+ %3 exceeds the limit %4 %3$")
                           .arg(j + 1)
                           .arg(QLatin1String(rate.name), QRegularExpression::escape(unit))
                           .arg(rate.peak / 2.0);
            }
        }
    }

    void refuses()
    {
        QFETCH(ExecutablePlan, plan);
        QFETCH(MotionGate, gate);
        QFETCH(int, joint);
        QFETCH(QString, reason);
        const auto passed = passGate(plan, gate);
        QVERIFY(!passed);
        const QString message = QString::fromStdString(passed.error().message);
        QVERIFY2(message.contains(QRegularExpression(reason)), qPrintable(message));
        QCOMPARE(passed.error().joint, joint);
    }

    void aRateIsTheSampledDifferenceOfThePlan()
    {
        // A second difference over [t - 2T, t] equals q'' somewhere in it (mean value theorem):
        // the reported acceleration lies between the quintic's analytic values there.
        MotionGate gate = gateAt(home());
        gate.limits[2].maxAccelDegS2 = 100.0;
        const auto passed = passGate(quinticMove(home(), 2, 30.0, 1.0), gate);
        QVERIFY(!passed);
        const QString message = QString::fromStdString(passed.error().message);
        const QRegularExpressionMatch m =
            QRegularExpression(QStringLiteral("^joint 3 at t = ([0-9.]+) s: acceleration ([0-9.]+) deg/s\\^2 exceeds the "
                                              "limit 100 deg/s\\^2$"))
                .match(message);
        QVERIFY2(m.hasMatch(), qPrintable(message));
        const double tS = m.captured(1).toDouble();
        const double valueDegS2 = m.captured(2).toDouble();
        const auto accel = [](double t) { return 30.0 * (60.0 * t - 180.0 * t * t + 120.0 * t * t * t); };
        QVERIFY2(valueDegS2 > 100.0 && valueDegS2 >= accel(tS - 2 * kPeriodS) && valueDegS2 <= accel(tS),
                 qPrintable(message));
    }

    void aPlanWithinEveryLimitPasses_data()
    {
        QTest::addColumn<double>("durationS");
        QTest::addColumn<int>("setpoints");
        QTest::newRow("one period") << 0.02 << 2;
        QTest::newRow("1 s") << 1.0 << 51;
        QTest::newRow("1.013 s: a last, short step") << 1.013 << 52;
    }

    void aPlanWithinEveryLimitPasses()
    {
        QFETCH(double, durationS);
        QFETCH(int, setpoints);
        MotionGate gate = gateAt(home());
        // A small move, far inside every limit: the count is one setpoint per tick plus the end.
        const ExecutablePlan plan = quinticMove(home(), 1, 0.001, durationS);
        const auto passed = passGate(plan, gate);
        QVERIFY2(passed, passed ? "" : passed.error().message.c_str());
        QCOMPARE(static_cast<int>(passed->size()), setpoints);
        QCOMPARE(passed->back()[1], home()[1] + 0.001);
    }

    void theUnpoweredArmHasNoStartToCheck()
    {
        MotionGate gate = gateAt(home());
        gate.holdingDeg.reset();
        QVERIFY(passGate(quinticMove(homeWith(4, -101.0), 4, 101.5, 6.0), gate));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestMotionGate)
#include "tst_motiongate.moc"
