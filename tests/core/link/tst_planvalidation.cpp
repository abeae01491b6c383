// The link's gate (passGate) for every joint: a position past either end of its range, a
// step faster than its velocity limit, a value that is not a number; each refused with the
// time, the joint, the value and the limit, and a value just inside passes. Acceleration and
// jerk rows per joint are in tst_motiongate; here their limits are out of the way.

#include "common/testmain.h"
#include "link/motiongate.h"
#include "robot/robotconfig.h"

#include <QtTest/QTest>

#include <cmath>
#include <limits>

using namespace spoonbot;

namespace {

//! Ten setpoints at the middle of every range, the arm standing still.
std::vector<JointVector> standingStill(const std::array<JointLimits, kJointCount> &limits)
{
    JointVector q;
    for (int j = 0; j < kJointCount; ++j)
        q[j] = 0.5 * (limits[std::size_t(j)].minDeg + limits[std::size_t(j)].maxDeg);
    return std::vector<JointVector>(10, q);
}

//! The setpoints as a plan the gate samples back exactly (one per period).
ExecutablePlan fromSetpoints(const std::vector<JointVector> &setpoints, double periodS)
{
    ExecutablePlan plan;
    plan.durationS = static_cast<double>(setpoints.size() - 1) * periodS;
    plan.at = [setpoints, periodS](double tS) {
        JointState state;
        state.q = setpoints[static_cast<std::size_t>(std::lround(tS / periodS))];
        return state;
    };
    return plan;
}

//! Position and velocity limits of the robot; acceleration and jerk never in the way.
MotionGate positionAndVelocityGate(double periodS)
{
    MotionGate gate;
    gate.periodS = periodS;
    gate.limits = defaultRobotModel().limits;
    for (JointLimits &l : gate.limits)
        l.maxAccelDegS2 = l.maxJerkDegS3 = 1e12;
    return gate;
}

} // namespace

class TestPlanValidation : public QObject
{
    Q_OBJECT

private slots:
    void refusesTheFirstViolation_data()
    {
        QTest::addColumn<int>("joint");
        QTest::addColumn<QString>("kind");
        for (int joint = 0; joint < kJointCount; ++joint) {
            for (const char *kind : {"above", "below", "fast", "nan"})
                QTest::addRow("joint %d %s", joint + 1, kind) << joint << QString(kind);
        }
    }
    void refusesTheFirstViolation()
    {
        QFETCH(int, joint);
        QFETCH(QString, kind);
        const auto limits = defaultRobotModel().limits;
        const JointLimits &l = limits[std::size_t(joint)];
        std::vector<JointVector> plan = standingStill(limits);
        const double middle = plan[0][joint];
        // Setpoint 4 is the bad one, a value just inside the limit passes. Positions are
        // reached in slow 0.5 s steps, so that no velocity limit is broken on the way.
        double periodS = 0.5;
        double inside = l.maxDeg + 0.5 * kPlanPositionToleranceDeg;
        double outside = l.maxDeg + 2.0 * kPlanPositionToleranceDeg;
        QString expected = QStringLiteral("outside %1..%2 deg").arg(l.minDeg).arg(l.maxDeg);
        if (kind == "below") {
            inside = l.minDeg - 0.5 * kPlanPositionToleranceDeg;
            outside = l.minDeg - 2.0 * kPlanPositionToleranceDeg;
        } else if (kind == "fast") {
            periodS = 0.02;
            inside = middle - 0.999 * l.maxVelocityDegS * periodS;
            outside = middle - 1.01 * l.maxVelocityDegS * periodS;
            expected = QStringLiteral("exceeds the limit %1 deg/s").arg(l.maxVelocityDegS);
        } else if (kind == "nan") {
            outside = std::numeric_limits<double>::quiet_NaN();
            expected = QStringLiteral("the position is not a number");
        }
        const MotionGate gate = positionAndVelocityGate(periodS);
        plan[4][joint] = inside;
        const auto passed = passGate(fromSetpoints(plan, periodS), gate);
        QVERIFY2(passed, passed ? "" : passed.error().message.c_str());
        plan[4][joint] = outside;
        const auto status = passGate(fromSetpoints(plan, periodS), gate);
        QVERIFY(!status.ok());
        QCOMPARE(status.error().joint, joint);
        QCOMPARE(status.error().code, kind == "nan" ? ErrorCode::InvalidArgument : ErrorCode::JointLimit);
        const QString message = QString::fromStdString(status.error().message);
        const QString at = QStringLiteral("joint %1 at t = %2 s: ").arg(joint + 1).arg(4 * periodS);
        QVERIFY2(message.startsWith(at), qPrintable(message));
        QVERIFY2(message.contains(expected), qPrintable(message));
    }

    void refusesAPlanWithoutSamples()
    {
        const auto status = passGate(ExecutablePlan{}, positionAndVelocityGate(0.02));
        QVERIFY(!status);
        QCOMPARE(status.error().code, ErrorCode::InvalidArgument);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestPlanValidation)
#include "tst_planvalidation.moc"
