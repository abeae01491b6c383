// The example feeding cycle end to end: level while carrying, spill and approach speed
// within their settings, no limit violation, continuous joins; dwell 0 splits the plan; a
// tilted taught pose is levelled.

#include "common/gravity.h"
#include "common/testmain.h"
#include "cycle/feedingcycle.h"
#include "cycle/motionpeaks.h"
#include "cycle/planmetrics.h"
#include "cycle/posesfile.h"
#include "robot/robotconfig.h"

#include <QtTest/QTest>

#include <cmath>

using namespace spoonbot;

namespace {

PosesFile example()
{
    const Result<PosesFile> file = loadPosesFile(QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json"));
    if (!file)
        qFatal("%s", file.error().message.c_str());
    return *file;
}

const PhaseMetrics *phase(const PlanMetrics &m, const char *name)
{
    for (const PhaseMetrics &p : m.phases) {
        if (p.phase == name)
            return &p;
    }
    return nullptr;
}

} // namespace

class TestFeedingCycle : public QObject
{
    Q_OBJECT

private slots:
    void exampleCycleDeliversGently_data()
    {
        QTest::addColumn<QString>("preset");
        QTest::addColumn<QString>("mode");
        QTest::addColumn<QString>("profile");
        for (const char *preset : {"gentle", "normal", "fast"}) {
            for (const char *mode : {"smooth", "stop"})
                QTest::addRow("%s %s", preset, mode) << preset << mode << "quintic";
        }
        QTest::newRow("normal stop scurve") << "normal" << "stop" << "scurve";
        QTest::newRow("normal smooth septic") << "normal" << "smooth" << "septic";
    }
    void exampleCycleDeliversGently()
    {
        QFETCH(QString, preset);
        QFETCH(QString, mode);
        QFETCH(QString, profile);
        PosesFile file = example();
        file.parameters.preset = *parseSpeedPreset(preset.toStdString());
        file.parameters.mode = *parseViaMode(mode.toStdString());
        file.parameters.profile = *parseProfile(profile.toStdString());
        const RobotModel model = defaultRobotModel();
        FeedingCyclePlanner planner(model);
        const Result<FeedingPlan> plan = planner.plan(file.poses, file.parameters);
        QVERIFY2(plan.ok(), plan.error().message.c_str());
        QVERIFY(!plan->afterContinue);

        const PlanMetrics m = computePlanMetrics(plan->plan, model);
        QStringList names;
        for (const PhaseMetrics &p : m.phases)
            names << QString::fromStdString(p.phase);
        QCOMPARE(names.join(','), QStringLiteral("to_bowl,dip,scoop,lift,transit,approach,dwell,retreat,return"));
        QVERIFY2(m.violations.empty(), m.violations.empty() ? "" : m.violations.front().toString().c_str());
        QVERIFY2(m.maxTiltDeg <= file.parameters.maxTiltDeg, qPrintable(QString::number(m.maxTiltDeg)));
        for (const char *carrying : {"lift", "transit", "approach"})
            QVERIFY(phase(m, carrying)->maxTiltDeg <= 5.0);
        QVERIFY2(m.maxSpillAngleDeg <= 10.0, qPrintable(QString::number(m.maxSpillAngleDeg)));
        // The joint legs keep the preset's tip-speed cap (it once overshot 250 by 0.7 %).
        const double capMmS = speedSettings(file.parameters.preset).legTipSpeedMmS;
        for (const char *leg : {"to_bowl", "transit", "return"}) {
            const double speedMmS = phase(m, leg)->maxTipSpeedMmS;
            QVERIFY2(speedMmS <= capMmS, qPrintable(QStringLiteral("%1: %2 mm/s").arg(leg).arg(speedMmS, 0, 'g', 12)));
        }
        // FK of the joint spline between IK nodes reads the tip speed to ~1e-4 relative.
        QVERIFY2(phase(m, "approach")->maxTipSpeedMmS <= 30.0 * (1 + 1e-3), qPrintable(QString::number(phase(m, "approach")->maxTipSpeedMmS, 'g', 12)));
        QVERIFY(phase(m, "approach")->maxTipSpeedMmS > 29.0);
        QCOMPARE(phase(m, "dwell")->durationS, 2.0);
        QVERIFY(m.maxVelocityJumpDegS < 1e-6);
        QVERIFY(m.maxAccelJumpDegS2 < 1e-6);

        // Ends at home at rest, passes the mouth.
        const JointState end = plan->plan.at(plan->plan.durationS());
        QVERIFY((end.q - model.homeDeg).cwiseAbs().maxCoeff() < 1e-9);
        const FkSolverDh fk(model);
        const double dwellStart = plan->plan.phases()[6].startS;
        const JointVector mouthTaught = *file.poses.mouth.jointsDeg;
        QVERIFY((fk.jntToSpoon(plan->plan.at(dwellStart).q).tipMm - fk.jntToSpoon(mouthTaught).tipMm).norm() < 1e-6);
        QCOMPARE(plan->plan.phaseAt(dwellStart + 1.0), std::string("dwell"));
    }

    // Dwell 0: the plan stops at the mouth; retreat and return wait for the user's Done.
    void zeroDwellWaitsForContinue()
    {
        PosesFile file = example();
        file.parameters.dwellS = 0.0;
        const RobotModel model = defaultRobotModel();
        FeedingCyclePlanner planner(model);
        const Result<FeedingPlan> plan = planner.plan(file.poses, file.parameters);
        QVERIFY(plan.ok());
        QCOMPARE(plan->plan.phases().back().phase, std::string("approach"));
        QVERIFY(plan->afterContinue.has_value());
        QCOMPARE(plan->afterContinue->phases().front().phase, std::string("retreat"));
        const JointState atMouth = plan->plan.at(plan->plan.durationS());
        QVERIFY((plan->afterContinue->at(0.0).q - atMouth.q).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY((plan->afterContinue->at(1e9).q - model.homeDeg).cwiseAbs().maxCoeff() < 1e-9);
    }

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
        PosesFile file = example();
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
        PosesFile file = example();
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
        const PosesFile file = example();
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
        PosesFile file = example();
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

    void badCyclesAreRefused_data()
    {
        QTest::addColumn<int>("what");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("needle");
        QTest::newRow("mouth out of reach") << 0 << int(ErrorCode::OutOfReach) << "mouth";
        QTest::newRow("no such bowl") << 1 << int(ErrorCode::InvalidArgument) << "bowl 3 does not exist";
        QTest::newRow("parabolic") << 2 << int(ErrorCode::Infeasible) << "profile parabolic does not start and end at rest";
        QTest::newRow("negative dip") << 3 << int(ErrorCode::InvalidArgument) << "dip_depth_mm is -5 mm";
        QTest::newRow("dip too deep") << 4 << int(ErrorCode::OutOfReach) << "dip at s =";
    }
    void badCyclesAreRefused()
    {
        QFETCH(int, what);
        QFETCH(int, code);
        QFETCH(QString, needle);
        PosesFile file = example();
        switch (what) {
        case 0: file.poses.mouth = TaughtPose{std::nullopt, SpoonTarget{Eigen::Vector3d(0, 900, 0), 0.0}}; break;
        case 1: file.parameters.bowl = 2; break;
        case 2: file.parameters.profile = *parseProfile("parabolic"); break;
        case 3: file.poses.bowls[0].dipDepthMm = -5; break;
        default: file.poses.bowls[0].dipDepthMm = 400; break;
        }
        FeedingCyclePlanner planner(defaultRobotModel());
        const Result<FeedingPlan> plan = planner.plan(file.poses, file.parameters);
        QVERIFY(!plan.ok());
        QCOMPARE(int(plan.error().code), code);
        QVERIFY2(QString::fromStdString(plan.error().message).contains(needle), plan.error().message.c_str());
    }

    void posesFileRoundTrips()
    {
        const PosesFile file = example();
        const Result<PosesFile> again = parsePosesFile(posesFileToJson(file));
        QVERIFY(again.ok());
        QCOMPARE(posesFileToJson(*again), posesFileToJson(file));
        QCOMPARE(again->poses.bowls.size(), std::size_t(1));
        QCOMPARE(again->poses.bowls[0].dipDepthMm, 20.0);
        QCOMPARE(again->parameters.approachSpeedMmS, 30.0);
    }

    void badPosesFilesNameTheField_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("needle");
        const QByteArray home = R"("home": {"joints_deg": [90, 90, 0, 0, -90]}, "mouth": {"tip_mm": [0, 250, -100], "pitch_deg": 0})";
        QTest::newRow("version") << QByteArray(R"({"schema_version": 2})") << "schema_version is 2";
        QTest::newRow("no bowls") << (R"({"schema_version": 1, )" + home + "}") << "bowls is missing";
        QTest::newRow("dip missing") << (R"({"schema_version": 1, )" + home + R"(, "bowls": [{"pose": {"joints_deg": [1,2,3,4,5]}, "scoop_length_mm": 1}]})")
                                     << "bowls[0].dip_depth_mm is missing; must be a number [mm]";
        QTest::newRow("short joints") << (R"({"schema_version": 1, )" + home + R"(, "bowls": [{"pose": {"joints_deg": [1,2]}, "dip_depth_mm": 1, "scoop_length_mm": 1}]})")
                                      << "bowls[0].pose.joints_deg must be an array of 5 numbers [deg]";
        QTest::newRow("bad preset") << (R"({"schema_version": 1, )" + home + R"(, "bowls": [{"pose": {"joints_deg": [1,2,3,4,5]}, "dip_depth_mm": 1, "scoop_length_mm": 1}], "parameters": {"preset": "turbo"}})")
                                    << "parameters.preset: speed preset 'turbo' is unknown";
    }
    void badPosesFilesNameTheField()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, needle);
        const Result<PosesFile> file = parsePosesFile(json);
        QVERIFY(!file.ok());
        QCOMPARE(file.error().code, ErrorCode::ConfigInvalid);
        QVERIFY2(QString::fromStdString(file.error().message).contains(needle), file.error().message.c_str());
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFeedingCycle)
#include "tst_feedingcycle.moc"
