// The example feeding cycle end to end: level while carrying, spill and approach speed
// within their settings, no limit violation, continuous joins; dwell 0 splits the plan.

#include "common/testmain.h"
#include "cycle/feedingcycle.h"
#include "cycletestsupport.h"
#include "robot/robotconfig.h"

#include <QtTest/QTest>

using namespace spoonbot;
using namespace spoonbot::test;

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
        PosesFile file = examplePoses();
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
        PosesFile file = examplePoses();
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
        PosesFile file = examplePoses();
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
        const PosesFile file = examplePoses();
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
