// spoonbot-cli plan with the time-optimal S-curve: from a moving start (--v0 --a0 --vf) and
// over a file of cases (--cases), checked against the planner library and the reference.

#include "clirun.h"
#include "common/samplesjson.h"
#include "common/testmain.h"
#include "trajectory/otgcasefile.h"
#include "trajectory/otgplanner.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QtTest/QTest>

#include <cmath>

using namespace spoonbot;
using spoonbot::test::curveOf;
using spoonbot::test::runCli;
using spoonbot::test::sampleValue;

namespace {

const QString kCases = QStringLiteral(SPOONBOT_SOURCE_DIR "/tests/data/ruckig-5dof-durations.csv");

} // namespace

class TestCliPlanCases : public QObject
{
    Q_OBJECT

private slots:
    void scurveFromAMovingStartToAMovingGoal()
    {
        const test::CliRun run = runCli({"plan", "--profile", "scurve", "--from", "0,90,0,0,0", "--to", "0,90,0,0,40",
                                         "--v0", "0,0,0,0,20", "--a0", "0,0,0,0,-50", "--vf", "0,0,0,0,10",
                                         "--vmax", "100,100,100,100,30", "--amax", "200,200,200,200,200",
                                         "--jmax", "1000,1000,1000,1000,1000", "--samples", "3", "--format", "json"});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        OtgInput in;
        for (OtgJointInput &j : in.joints)
            j = OtgJointInput{JerkLimits{100.0, 200.0, 1000.0}, JerkState{}, 0.0, 0.0};
        in.joints[1].start.positionDeg = in.joints[1].goalDeg = 90.0;
        in.joints[4] = OtgJointInput{JerkLimits{30.0, 200.0, 1000.0}, JerkState{0.0, 20.0, -50.0}, 40.0, 10.0};
        const Result<OtgTrajectory> expected = planOtg(in);
        QVERIFY(expected.ok());
        const QJsonObject plan = run.json();
        const double T = curveOf(plan)[QStringLiteral("duration_s")].toDouble();
        QVERIFY2(std::abs(T - expected->durationS()) <= 1e-12 * T, qPrintable(QString::number(T, 'g', 17)));
        QCOMPARE(sampleValue(plan, 0, QStringLiteral("v5_deg_s")), 20.0);
        QCOMPARE(sampleValue(plan, 0, QStringLiteral("a5_deg_s2")), -50.0);
        QVERIFY(std::abs(sampleValue(plan, 2, QStringLiteral("q5_deg")) - 40.0) < 1e-9);
        QVERIFY(std::abs(sampleValue(plan, 2, QStringLiteral("v5_deg_s")) - 10.0) < 1e-9);
        QVERIFY(std::abs(sampleValue(plan, 2, QStringLiteral("a5_deg_s2"))) < 1e-9);
    }

    void casesFileGivesTheReferenceDurations()
    {
        const test::CliRun run = runCli({"plan", "--cases", kCases, "--format", "csv"});
        QCOMPARE(run.exitCode, 0);
        const Result<std::vector<OtgCase>> reference = readOtgCases(kCases.toStdString());
        QVERIFY(reference.ok());
        const QList<QByteArray> lines = run.out.trimmed().split('\n');
        QCOMPARE(lines.first(), QByteArray("case,duration_s,plan_ns"));
        QCOMPARE(lines.size(), 1 + static_cast<int>(reference->size()));
        int planned = 0;
        for (int i = 1; i < lines.size(); ++i) {
            const QList<QByteArray> cells = lines.at(i).split(',');
            const OtgCase &c = reference->at(static_cast<std::size_t>(i - 1));
            QCOMPARE(cells.size(), 3);
            QCOMPARE(cells.at(0).toStdString(), c.id);
            QVERIFY(cells.at(2).toDouble() > 0.0);
            if (cells.at(1).isEmpty()) {
                QVERIFY2(run.err.contains(QStringLiteral("case %1: ").arg(QString::fromStdString(c.id))), c.id.c_str());
                continue;
            }
            ++planned;
            QVERIFY2(std::abs(cells.at(1).toDouble() - c.referenceDurationS) <= 1e-9 * c.referenceDurationS, c.id.c_str());
        }
        QCOMPARE(planned, 2939); // the rest are listed in tests/data/otg-known-failures.txt
    }

    void casesAsJson()
    {
        const test::CliRun run = runCli({"plan", "--cases", kCases, "--format", "json"});
        QCOMPARE(run.exitCode, 0);
        const QJsonObject out = run.json();
        QCOMPARE(out[QStringLiteral("schema")].toString(), QStringLiteral("spoonbot.plancases/1"));
        const QJsonArray cases = out[QStringLiteral("cases")].toArray();
        QCOMPARE(cases.size(), 3000);
        const QJsonObject first = cases.at(0).toObject();
        QCOMPARE(first[QStringLiteral("case")].toString(), QStringLiteral("0"));
        QVERIFY(std::abs(first[QStringLiteral("duration_s")].toDouble() - 1.571742036134907) < 1e-9);
        QVERIFY(cases.at(55).toObject()[QStringLiteral("duration_s")].isNull()); // refused: must overshoot vMax
    }

    void aMissingFileExitsTwoNamingIt()
    {
        const test::CliRun run = runCli({"plan", "--cases", "/nonexistent/cases.csv"});
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(QStringLiteral("cannot open cases file '/nonexistent/cases.csv'")), qPrintable(run.err));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCliPlanCases)
#include "tst_cli_plancases.moc"
