// JointPlan::at tells the truth at its ends: at t = 0 and t = T it is the motion's own state
// (a plan that ends moving says so, and the gate and the charts see it); only outside [0, T]
// is the arm held at rest.

#include "common/testmain.h"
#include "cycle/jointplan.h"
#include "robot/robotconfig.h"
#include "trajectory/planner.h"

#include <QtTest/QTest>

using namespace spoonbot;

class TestJointPlan : public QObject
{
    Q_OBJECT

private slots:
    void endsAreTheMotionsOwnState()
    {
        // The paper's parabola: joint 5 from -101 to 0.5 deg in 6 s, from rest, ends at 2·Δ/T.
        TrajectoryInput in;
        in.startDeg = defaultRobotModel().homeDeg;
        in.goalDeg = in.startDeg;
        in.startDeg[4] = -101.0;
        in.goalDeg[4] = 0.5;
        in.profile = parseProfile("parabolic").value();
        in.durationS = 6.0;
        in.limits = defaultRobotModel().limits;
        const Result<Trajectory> parabola = planTrajectory(in);
        QVERIFY(parabola);
        JointPlan plan;
        plan.append("move", *parabola);

        const double endVelocityDegS = 2.0 * 101.5 / 6.0;
        QCOMPARE(plan.at(6.0).v[4], endVelocityDegS);
        QCOMPARE(plan.at(6.0).q[4], 0.5);
        QCOMPARE(plan.at(0.0).v[4], 0.0);
        QVERIFY(plan.at(0.0).a[4] > 0.0);
        QCOMPARE(plan.at(6.0 + 1e-9).v[4], 0.0); // held after the end
        QCOMPARE(plan.at(6.0 + 1e-9).q[4], 0.5);
        QCOMPARE(plan.at(-1e-9).a[4], 0.0);     // held before the start
        QCOMPARE(plan.at(-1e-9).q[4], -101.0);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestJointPlan)
#include "tst_jointplan.moc"
