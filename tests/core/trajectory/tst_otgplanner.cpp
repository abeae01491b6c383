// Exact hand cases of the OTG planner (closed-form durations), synchronisation through a
// blocked interval, and the validation gate's messages.

#include "common/testmain.h"
#include "otgtestsupport.h"
#include "trajectory/durationset.h"
#include "trajectory/otgplanner.h"

#include <QtTest/QTest>

#include <cmath>

using namespace spoonbot;
using namespace spoonbot::test;

namespace {

const JerkLimits kLimits{100.0, 400.0, 2000.0}; //!< [deg/s, deg/s^2, deg/s^3] vMax >= aMax^2 / jMax

//! Joint 1 moves as given, the others stay at rest at 0 with wide limits.
OtgInput oneJoint(const JerkLimits &limits, const JerkState &start, double goalDeg, double goalVelocityDegS)
{
    OtgInput in;
    for (OtgJointInput &j : in.joints)
        j.limits = kLimits;
    in.joints[0] = OtgJointInput{limits, start, goalDeg, goalVelocityDegS};
    return in;
}

DurationSet durationsOf(const OtgJointInput &j)
{
    const double v0 = j.start.velocityDegS;
    const double a0 = j.start.accelDegS2;
    return DurationSet(ExtremalPath(j.limits, v0, a0, j.goalVelocityDegS, +1),
                       ExtremalPath(j.limits, v0, a0, j.goalVelocityDegS, -1), j.goalDeg - j.start.positionDeg);
}

} // namespace

class TestOtgPlanner : public QObject
{
    Q_OBJECT

private slots:
    void closedFormDurations_data()
    {
        QTest::addColumn<double>("vMax");
        QTest::addColumn<double>("aMax");
        QTest::addColumn<double>("jMax");
        QTest::addColumn<double>("v0");
        QTest::addColumn<double>("a0");
        QTest::addColumn<double>("distance");
        QTest::addColumn<double>("vf");
        QTest::addColumn<double>("expectedS");
        // d / vMax + vMax / aMax + aMax / jMax with both plateaus.
        QTest::newRow("rest, both plateaus") << 100.0 << 400.0 << 2000.0 << 0.0 << 0.0 << 200.0 << 0.0 << 2.45;
        QTest::newRow("rest, backwards") << 100.0 << 400.0 << 2000.0 << 0.0 << 0.0 << -200.0 << 0.0 << 2.45;
        // Four jerk phases of (d / (2 jMax))^(1/3) = 0.1 s each, no limit reached.
        QTest::newRow("rest, jerk only") << 1000.0 << 1e4 << 1000.0 << 0.0 << 0.0 << 2.0 << 0.0 << 0.4;
        // Cruising at the goal velocity already: the distance at vMax.
        QTest::newRow("cruise through") << 50.0 << 400.0 << 2000.0 << 50.0 << 0.0 << 100.0 << 50.0 << 2.0;
        // Braking from vMax at aMax: (v / aMax + aMax / jMax), travelling v / 2 times that.
        QTest::newRow("stop from vMax") << 100.0 << 400.0 << 2000.0 << 100.0 << 0.0 << 22.5 << 0.0 << 0.45;
        // Already accelerating at aMax: ramp to 0 in aMax / jMax = 0.2 s gains 40 deg/s.
        QTest::newRow("ramp down only") << 100.0 << 400.0 << 2000.0 << 20.0 << 400.0 << (20.0 * 0.2 + 400.0 * 0.04 / 2.0 - 2000.0 * 0.008 / 6.0) << 60.0 << 0.2;
        QTest::newRow("no move") << 100.0 << 400.0 << 2000.0 << 0.0 << 0.0 << 0.0 << 0.0 << 0.0;
    }

    void closedFormDurations()
    {
        QFETCH(double, vMax);
        QFETCH(double, aMax);
        QFETCH(double, jMax);
        QFETCH(double, v0);
        QFETCH(double, a0);
        QFETCH(double, distance);
        QFETCH(double, vf);
        QFETCH(double, expectedS);
        const OtgInput in = oneJoint(JerkLimits{vMax, aMax, jMax}, JerkState{10.0, v0, a0}, 10.0 + distance, vf);
        const Result<OtgTrajectory> r = planOtg(in);
        QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
        QVERIFY2(std::abs(r->durationS() - expectedS) <= 1e-12 * std::max(1.0, expectedS),
                 qPrintable(QString("duration %1 s, expected %2 s").arg(r->durationS(), 0, 'g', 17).arg(expectedS)));
        const OtgCheck check = checkOtg(*r, in, 2000);
        QVERIFY2(check.limitExcess <= 1e-12, check.worst.c_str());
        QVERIFY(check.endError <= 1e-12);
        QCOMPARE(r->limitingJoint(), 0);
        // Time-optimal: the limiting joint's profile touches a limit it has (7 phases at most).
        QVERIFY(r->joint(0).phaseCount() <= 7);
    }

    void slowerJointsStretchToTheCommonDuration()
    {
        OtgInput in = oneJoint(kLimits, JerkState{0.0, 0.0, 0.0}, 200.0, 0.0);
        in.joints[1] = OtgJointInput{JerkLimits{50.0, 100.0, 500.0}, JerkState{5.0, 0.0, 0.0}, 0.0, 0.0};
        in.joints[2] = OtgJointInput{kLimits, JerkState{0.0, -30.0, 100.0}, 3.0, 0.0};
        in.joints[3] = OtgJointInput{kLimits, JerkState{0.0, 0.0, 0.0}, 40.0, 20.0};
        const Result<OtgTrajectory> r = planOtg(in);
        QVERIFY(r.ok());
        QCOMPARE(r->durationS(), 2.45);
        const OtgCheck check = checkOtg(*r, in, 4000);
        QVERIFY2(check.limitExcess <= 1e-12, check.worst.c_str());
        QVERIFY2(check.endError <= 1e-12, qPrintable(QString::number(check.endError)));
        QVERIFY(check.durationError <= 1e-14);
    }

    // Reference case 1406: joint 5 alone needs 0.738 s, but between about 0.85 s and 2.66 s it
    // cannot land exactly (its farthest travel dips below the goal); joint 2 needs 1.549 s,
    // inside that gap, so all end together at the gap's end (Ruckig: 2.65918546828641 s).
    void blockedIntervalPushesTheDuration()
    {
        OtgInput in;
        for (OtgJointInput &j : in.joints)
            j.limits = kLimits;
        in.joints[1] = OtgJointInput{JerkLimits{142.71761371452777, 784.6776714824523, 5746.300829197402},
                                     JerkState{-30.35231164800534, 74.122846871949662, -474.47396062670498},
                                     143.04509463868936, -27.150867246681184};
        in.joints[4] = OtgJointInput{JerkLimits{271.86161947382249, 190.56209716575188, 3499.6966349041281},
                                     JerkState{-23.26756742266447, -210.92102689286045, -103.86852750054234},
                                     -149.69310761328509, -108.23900405564341};
        const DurationSet fast = durationsOf(in.joints[4]);
        const DurationSet slow = durationsOf(in.joints[1]);
        QCOMPARE(fast.blockedCount(), 1);
        QCOMPARE(slow.blockedCount(), 0);
        QVERIFY(fast.minimumS() < 0.75);
        QVERIFY(slow.minimumS() > fast.blockedBeginS(0));
        QVERIFY(slow.minimumS() < fast.blockedEndS(0));
        const Result<OtgTrajectory> r = planOtg(in);
        QVERIFY(r.ok());
        QVERIFY(std::abs(r->durationS() - 2.65918546828641) <= 1e-9 * 2.66);
        QCOMPARE(r->durationS(), fast.blockedEndS(0));
        QCOMPARE(r->limitingJoint(), 4);
        const OtgCheck check = checkOtg(*r, in, 4000);
        QVERIFY2(check.limitExcess <= 1e-12, check.worst.c_str());
        QVERIFY(check.endError <= 1e-10);
    }

    void badInputIsRefusedByName_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<double>("value");
        QTest::addColumn<QString>("code");
        QTest::addColumn<QString>("message");
        // field: 0 vMax, 1 aMax, 2 jMax, 3 v0, 4 a0, 5 goal, 6 vf (of joint 3; others valid)
        QTest::newRow("NaN goal") << 5 << double(NAN) << "invalid_argument" << "joint 3: goal position is nan deg; must be finite";
        QTest::newRow("zero jerk limit") << 2 << 0.0 << "invalid_argument" << "joint 3: max jerk is 0 deg/s^3; must be > 0";
        QTest::newRow("negative velocity limit") << 0 << -5.0 << "invalid_argument" << "joint 3: max velocity is -5 deg/s; must be > 0";
        QTest::newRow("start too fast") << 3 << 120.0 << "joint_limit" << "joint 3: start velocity 120 deg/s exceeds the velocity limit 100 deg/s";
        QTest::newRow("start accel too high") << 4 << -401.0 << "joint_limit" << "joint 3: start acceleration -401 deg/s^2 exceeds the acceleration limit 400 deg/s^2";
        QTest::newRow("goal too fast") << 6 << -101.0 << "joint_limit" << "joint 3: goal velocity -101 deg/s exceeds the velocity limit 100 deg/s";
        // v0 = 70 and a0 = 400: ramping to 0 at 2000 deg/s^3 still adds 40 deg/s -> 110 deg/s.
        QTest::newRow("must overshoot") << 4 << 400.0 << "infeasible"
                                        << "joint 3: start acceleration 400 deg/s^2 at velocity 70 deg/s must overshoot the velocity limit 100 deg/s (reaches 110 deg/s when braked at full jerk)";
    }

    void badInputIsRefusedByName()
    {
        QFETCH(int, field);
        QFETCH(double, value);
        QFETCH(QString, code);
        QFETCH(QString, message);
        OtgInput in;
        for (OtgJointInput &j : in.joints)
            j.limits = kLimits;
        OtgJointInput &j = in.joints[2];
        j.start.velocityDegS = field == 4 ? 70.0 : 0.0;
        double *fields[] = {&j.limits.maxVelocityDegS, &j.limits.maxAccelDegS2, &j.limits.maxJerkDegS3,
                            &j.start.velocityDegS, &j.start.accelDegS2, &j.goalDeg, &j.goalVelocityDegS};
        *fields[field] = value;
        const Result<OtgTrajectory> r = planOtg(in);
        QVERIFY(!r.ok());
        QCOMPARE(QString(errorCodeName(r.error().code)), code);
        QCOMPARE(r.error().joint, 2);
        QCOMPARE(QString::fromStdString(r.error().message), message);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestOtgPlanner)
#include "tst_otgplanner.moc"
