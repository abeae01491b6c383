// What each part of the example cycle does: the joint legs keep the preset's share of every
// rate limit, the spill cap slows only the carrying leg, the straight lines follow the
// spoon's heading, and tilted taught poses are re-solved level.

#include "common/gravity.h"
#include "common/testmain.h"
#include "cycle/feedingcycle.h"
#include "cycle/motionpeaks.h"
#include "cycletestsupport.h"
#include "robot/robotconfig.h"

#include <QtTest/QTest>

#include <cmath>

using namespace spoonbot;
using namespace spoonbot::test;

class TestFeedingCycleParts : public QObject
{
    Q_OBJECT

private slots:
    // Every joint leg keeps the preset's share of each joint rate limit. A short leg (home
    // next to the bowl) is timed by jerk, a long one by velocity and acceleration.
    void jointLegsKeepThePresetsShareOfTheLimits_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<double>("homeJoint1Deg");
        for (const char *preset : {"gentle", "normal", "fast"}) {
            QTest::addRow("%s, example home", preset) << preset << 90.0;
            QTest::addRow("%s, home next to the bowl", preset) << preset << 58.0;
        }
    }
    void jointLegsKeepThePresetsShareOfTheLimits()
    {
        QFETCH(QString, preset);
        QFETCH(double, homeJoint1Deg);
        PosesFile file = examplePoses();
        file.parameters.preset = *parseSpeedPreset(preset.toStdString());
        if (homeJoint1Deg != 90.0) {
            JointVector home = *file.poses.bowls[0].above.jointsDeg;
            home[0] = homeJoint1Deg;
            file.poses.home = TaughtPose{home, {}};
        }
        const RobotModel model = defaultRobotModel();
        FeedingCyclePlanner planner(model);
        const Result<FeedingPlan> plan = planner.plan(file.poses, file.parameters);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        const double share = speedSettings(file.parameters.preset).jointLimitFraction * (1.0 + 1e-6);
        for (const PlanSegment &segment : plan->plan.segments()) {
            if (segment.phase != "to_bowl" && segment.phase != "transit" && segment.phase != "return")
                continue;
            const MotionPeaks peaks = scanMotionPeaks(segment.motion);
            for (std::size_t j = 0; j < kJointCount; ++j) {
                const JointLimits &l = model.limits[j];
                const QString where = QStringLiteral("%1 joint %2").arg(segment.phase.c_str()).arg(j + 1);
                QVERIFY2(peaks.velocity[j].value <= share * l.maxVelocityDegS, qPrintable(where));
                QVERIFY2(peaks.acceleration[j].value <= share * l.maxAccelDegS2, qPrintable(where));
                QVERIFY2(peaks.jerk[j].value <= share * l.maxJerkDegS3, qPrintable(where));
            }
        }
    }

    // A strict spill angle slows the carrying leg (transit) until its tip acceleration is under
    // g sin(angle); the empty leg to the bowl keeps its own timing.
    void spillCapSlowsOnlyTheCarryingLeg()
    {
        PosesFile file = examplePoses();
        const RobotModel model = defaultRobotModel();
        FeedingCyclePlanner planner(model);
        const Result<FeedingPlan> usual = planner.plan(file.poses, file.parameters);
        QVERIFY(usual.ok());
        const PlanMetrics before = computePlanMetrics(usual->plan, model);
        file.parameters.maxSpillAngleDeg = 1.0;
        const Result<FeedingPlan> strict = planner.plan(file.poses, file.parameters);
        QVERIFY2(strict.ok(), strict.error().message.c_str());
        const PlanMetrics after = computePlanMetrics(strict->plan, model);

        const double allowedMmS2 = kGravityMS2 * 1000.0 * std::sin(degToRad(1.0));
        QVERIFY2(phase(before, "transit")->maxTipAccelMmS2 > allowedMmS2, "the cap must bind for this test");
        QVERIFY2(phase(after, "transit")->maxTipAccelMmS2 <= allowedMmS2,
                 qPrintable(QString::number(phase(after, "transit")->maxTipAccelMmS2)));
        QVERIFY(phase(after, "transit")->durationS > phase(before, "transit")->durationS);
        QCOMPARE(phase(after, "to_bowl")->durationS, phase(before, "to_bowl")->durationS);
    }

    // The straight lines go where the poses file says: down into the food, forward along the
    // spoon's heading, up again; the approach ends at the mouth, coming along the heading.
    void linesFollowTheSpoonsHeading()
    {
        const PosesFile file = examplePoses();
        const RobotModel model = defaultRobotModel();
        const FkSolverDh fk(model);
        FeedingCyclePlanner planner(model);
        const Result<FeedingPlan> plan = planner.plan(file.poses, file.parameters);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        const std::vector<PhaseSpan> phases = plan->plan.phases();
        const auto tipAt = [&](double tS) { return fk.jntToSpoon(plan->plan.at(tS).q); };
        const auto headingOf = [](const SpoonPose &pose) {
            Eigen::Vector3d forward = pose.T_base_tool.linear().col(0);
            forward.z() = 0.0;
            return Eigen::Vector3d(forward.normalized());
        };
        const SpoonPose above = tipAt(phases[1].startS);
        const Eigen::Vector3d down(0.0, 0.0, -20.0);
        const Eigen::Vector3d scoopEndMm = above.tipMm + down + 15.0 * headingOf(above);
        QVERIFY((tipAt(phases[2].startS).tipMm - (above.tipMm + down)).norm() < 1e-6);
        QVERIFY((tipAt(phases[3].startS).tipMm - scoopEndMm).norm() < 1e-6);
        QVERIFY((tipAt(phases[4].startS).tipMm - (scoopEndMm - down)).norm() < 1e-6);
        const SpoonPose mouth = tipAt(phases[6].startS);
        QVERIFY((tipAt(phases[5].startS).tipMm - (mouth.tipMm - 30.0 * headingOf(mouth))).norm() < 1e-6);
    }

    // Taught with the spoon tilted: the cycle re-solves bowl and mouth level, tip kept.
    void tiltedTaughtPosesAreLevelled_data()
    {
        QTest::addColumn<double>("bowlTiltDeg");
        QTest::addColumn<double>("mouthTiltDeg");
        QTest::newRow("bowl tilted up") << 12.0 << 0.0;
        QTest::newRow("mouth tilted down") << 0.0 << -12.0;
        QTest::newRow("both tilted") << -8.0 << 8.0;
    }
    void tiltedTaughtPosesAreLevelled()
    {
        QFETCH(double, bowlTiltDeg);
        QFETCH(double, mouthTiltDeg);
        PosesFile file = examplePoses();
        // Joint 5 pitches the spoon down as it grows.
        (*file.poses.bowls[0].above.jointsDeg)[4] -= bowlTiltDeg;
        (*file.poses.mouth.jointsDeg)[4] -= mouthTiltDeg;
        const RobotModel model = defaultRobotModel();
        const FkSolverDh fk(model);
        const SpoonPose bowlTaught = fk.jntToSpoon(*file.poses.bowls[0].above.jointsDeg);
        const SpoonPose mouthTaught = fk.jntToSpoon(*file.poses.mouth.jointsDeg);
        QVERIFY2(std::abs(bowlTaught.pitchDeg - bowlTiltDeg) < 0.01, qPrintable(QString::number(bowlTaught.pitchDeg)));
        QVERIFY2(std::abs(mouthTaught.pitchDeg - mouthTiltDeg) < 0.01, qPrintable(QString::number(mouthTaught.pitchDeg)));

        FeedingCyclePlanner planner(model);
        const Result<FeedingPlan> plan = planner.plan(file.poses, file.parameters);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        const std::vector<PhaseSpan> phases = plan->plan.phases();
        QCOMPARE(phases[1].phase, std::string("dip"));
        QCOMPARE(phases[6].phase, std::string("dwell"));
        const SpoonPose atBowl = fk.jntToSpoon(plan->plan.at(phases[1].startS).q);
        const SpoonPose atMouth = fk.jntToSpoon(plan->plan.at(phases[6].startS).q);
        QVERIFY2(std::abs(atBowl.pitchDeg) < 1e-6, qPrintable(QString::number(atBowl.pitchDeg)));
        QVERIFY2(std::abs(atMouth.pitchDeg) < 1e-6, qPrintable(QString::number(atMouth.pitchDeg)));
        QVERIFY((atBowl.tipMm - bowlTaught.tipMm).norm() < 1e-6);
        QVERIFY((atMouth.tipMm - mouthTaught.tipMm).norm() < 1e-6);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFeedingCycleParts)
#include "tst_feedingcycleparts.moc"
