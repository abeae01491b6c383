// spoonbot-cli's outputs agree: every data subcommand takes --format text|json|csv, JSON
// names its schema, CSV headers carry units, violations are never silent, --strict exits 3.

#include "clirun.h"
#include "common/samplesjson.h"
#include "common/testmain.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QtTest/QTest>

namespace {

using spoonbot::test::runCli;
using Run = spoonbot::test::CliRun;

const QString kExample = QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json");
const QStringList kPaperMove = {"--from", "-12.5,120,0.5,0.5,-101", "--to", "0.5,76,-69,-6,0.5", "--duration", "6"};
//! Septic, 40 deg in 2 s: peak 2.1875 * 40 / 2 = 43.75 deg/s, 70 % over a 25.7 deg/s limit on joint 5.
const QStringList kTooFast = {"--profile", "septic", "--from", "0,90,0,0,0", "--to", "0,90,0,0,40", "--duration", "2",
                              "--vmax", "100,100,100,100,25.7"};

QStringList withFormat(const QStringList &arguments, const QString &format)
{
    return arguments + QStringList{"--format", format};
}

} // namespace

class TestCliFormats : public QObject
{
    Q_OBJECT

private slots:
    void everyDataCommandTakesEveryFormat_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("schema");
        QTest::addColumn<QString>("csvHeader"); // how the CSV header starts
        QTest::newRow("fk") << QStringList{"fk", "--joints", "180,90,0,0,-90"} << "spoonbot.pose/1" << "q1_deg,";
        QTest::newRow("ik") << QStringList{"ik", "--position", "150,0,-250", "--seed", "0,90,-60,-30,0"} << "spoonbot.ik/1"
                            << "q1_deg,";
        QTest::newRow("plan") << (QStringList{"plan"} + kPaperMove) << "spoonbot.samples/1" << "curve,phase,t_s,q1_deg,";
        QTest::newRow("coeffs") << (QStringList{"coeffs"} + kPaperMove) << "spoonbot.coeffs/1" << "joint,c0_deg,c1_deg_s,";
        QTest::newRow("compare") << (QStringList{"compare"} + kPaperMove) << "spoonbot.metrics/1"
                                 << "curve,joint,duration_s,peak_velocity_deg_s,";
        QTest::newRow("ports") << QStringList{"ports"} << "spoonbot.ports/1" << "port,name,";
        QTest::newRow("cycle") << QStringList{"cycle", "--poses", kExample} << "spoonbot.samples/1" << "curve,phase,t_s,";
        QTest::newRow("via") << QStringList{"via", "--waypoints", "0,90,0,0,-90;20,80,-10,0,-80"} << "spoonbot.samples/1"
                             << "curve,phase,t_s,";
    }
    void everyDataCommandTakesEveryFormat()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, schema);
        QFETCH(QString, csvHeader);
        const Run json = runCli(withFormat(arguments, "json"));
        QVERIFY2(json.exitCode == 0, qPrintable(json.err));
        QCOMPARE(json.json().value("schema").toString(), schema);
        const Run csv = runCli(withFormat(arguments, "csv"));
        QVERIFY2(csv.exitCode == 0, qPrintable(csv.err));
        QVERIFY2(csv.out.startsWith(csvHeader.toUtf8()), csv.out.left(80).constData());
        QVERIFY(csv.out.count('\n') >= 2); // a header and at least one row
        const Run text = runCli(withFormat(arguments, "text"));
        QVERIFY2(text.exitCode == 0, qPrintable(text.err));
        QVERIFY(!text.out.isEmpty());
        QVERIFY(!text.out.startsWith('{'));
        QCOMPARE(runCli(arguments).out, text.out); // text is the default
    }

    void samplesJsonHasOneSampleALine()
    {
        // 6 s at 100 Hz: 601 rows, each on its own line (it was one number a line, 542 KB).
        const Run run = runCli(QStringList{"plan", "--rate", "100", "--format", "json"} + kPaperMove);
        QCOMPARE(run.exitCode, 0);
        int rows = 0;
        for (const QByteArray &line : run.out.split('\n')) {
            const QByteArray row = line.trimmed();
            rows += row.startsWith('[') && (row.endsWith("],") || row.endsWith(']')) && row.count(',') >= 20;
        }
        QCOMPARE(rows, 601);
        QVERIFY2(run.out.size() < 300 * 1024, qPrintable(QString::number(run.out.size())));
    }

    void unboundedPeaksAreNullInJsonAndUnboundedInText_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<bool>("accelerationUnbounded");
        QTest::addColumn<bool>("jerkUnbounded");
        // The parabolic ends moving (33.8 deg/s against rest): a and j step there. The cubic's
        // acceleration steps at both ends (16.9 deg/s^2): j is unbounded. The septic stops smoothly.
        QTest::newRow("parabolic") << "parabolic" << true << true;
        QTest::newRow("cubic") << "cubic" << false << true;
        QTest::newRow("septic") << "septic" << false << false;
    }

    void unboundedPeaksAreNullInJsonAndUnboundedInText()
    {
        QFETCH(QString, profile);
        QFETCH(bool, accelerationUnbounded);
        QFETCH(bool, jerkUnbounded);
        const QStringList arguments = QStringList{"plan", "--profile", profile} + kPaperMove;
        const QJsonObject joint5 = spoonbot::test::jointMetrics(runCli(withFormat(arguments, "json")).json(), 5);
        QCOMPARE(joint5[QStringLiteral("peak_acceleration_deg_s2")].isNull(), accelerationUnbounded);
        QCOMPARE(joint5[QStringLiteral("peak_jerk_deg_s3")].isNull(), jerkUnbounded);
        QVERIFY(joint5[QStringLiteral("peak_velocity_deg_s")].isDouble());
        const Run text = runCli(arguments);
        QByteArray joint5Row;
        for (const QByteArray &line : text.out.split('\n'))
            if (line.simplified().startsWith(profile.toUtf8() + " 5 "))
                joint5Row = line;
        QCOMPARE(joint5Row.count("unbounded"), int(accelerationUnbounded) + int(jerkUnbounded));
        const Run csv = runCli(QStringList{"compare", "--profiles", profile, "--format", "csv"} + kPaperMove);
        const QList<QByteArray> cells = csv.out.trimmed().split('\n').last().split(',');
        QCOMPARE(cells.at(5).isEmpty(), accelerationUnbounded); // peak_acceleration_deg_s2 of joint 5
        QCOMPARE(cells.at(6).isEmpty(), jerkUnbounded);
    }

    void violationsAreReportedInEveryFormat_data()
    {
        QTest::addColumn<QString>("format");
        QTest::addColumn<bool>("onStdout");
        QTest::addColumn<bool>("onStderr");
        QTest::newRow("text") << "text" << true << false;
        QTest::newRow("json") << "json" << true << true;
        QTest::newRow("csv") << "csv" << false << true;
    }
    void violationsAreReportedInEveryFormat()
    {
        QFETCH(QString, format);
        QFETCH(bool, onStdout);
        QFETCH(bool, onStderr);
        const QString violation = "velocity of joint 5 is 43.75 deg/s at t = 1 s; limit is 25.7 deg/s";
        const Run run = runCli(withFormat(QStringList{"plan"} + kTooFast, format));
        QCOMPARE(run.exitCode, 0); // reported, not refused: --strict refuses
        QCOMPARE(QString::fromUtf8(run.out).contains(violation), onStdout);
        QCOMPARE(run.err.contains("spoonbot-cli: violation: septic: " + violation), onStderr);
        if (format == "json") {
            const QJsonObject v = spoonbot::test::curveOf(run.json()).value("metrics").toObject().value("violations").toArray().at(0).toObject();
            QCOMPARE(v["joint"].toInt(), 5);
            QCOMPARE(v["quantity"].toString(), QStringLiteral("velocity"));
            QCOMPARE(v["value"].toDouble(), 43.75);
            QCOMPARE(v["limit"].toDouble(), 25.7);
            QCOMPARE(v["unit"].toString(), QStringLiteral("deg/s"));
        }
    }

    void strictExitsThreeOnAnyViolation_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<int>("exitCode");
        QTest::newRow("plan too fast") << (QStringList{"plan"} + kTooFast) << 3;
        QTest::newRow("plan within") << QStringList{"plan", "--from", "0,90,0,0,0", "--to", "0,90,0,0,40", "--duration", "6"} << 0;
        QTest::newRow("compare too fast") << (QStringList{"compare", "--profiles", "septic"} + kTooFast.mid(2)) << 3;
        // The parabolic ends moving: its acceleration is unbounded, a violation.
        QTest::newRow("compare parabolic") << (QStringList{"compare", "--profiles", "parabolic"} + kPaperMove) << 3;
        QTest::newRow("compare septic") << (QStringList{"compare", "--profiles", "septic"} + kPaperMove) << 0;
        QTest::newRow("cycle") << QStringList{"cycle", "--poses", kExample} << 0;
        QTest::newRow("via") << QStringList{"via", "--waypoints", "0,90,0,0,-90;20,80,-10,0,-80"} << 0;
    }
    void strictExitsThreeOnAnyViolation()
    {
        QFETCH(QStringList, arguments);
        QFETCH(int, exitCode);
        for (const char *format : {"text", "json", "csv"}) {
            const Run run = runCli(withFormat(arguments + QStringList{"--strict"}, format));
            QVERIFY2(run.exitCode == exitCode, qPrintable(QStringLiteral("%1: exit %2: %3").arg(format).arg(run.exitCode).arg(run.err)));
            QVERIFY(!run.out.isEmpty()); // the output is printed all the same
            QCOMPARE(run.err.contains("--strict"), exitCode == 3);
        }
    }

    void trapezoidalIsTheNameOfLspb_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("trapezoidal") << "trapezoidal";
        QTest::newRow("lspb") << "lspb";
    }
    void trapezoidalIsTheNameOfLspb()
    {
        QFETCH(QString, name);
        const Run run = runCli(QStringList{"plan", "--profile", name, "--format", "json"} + kPaperMove);
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QCOMPARE(spoonbot::test::curveOf(run.json())["profile"].toString(), QStringLiteral("trapezoidal"));
        QVERIFY(runCli({"plan", "--help"}).out.contains("trapezoidal"));
    }

    void compareListsTheJointsThatMove_data()
    {
        QTest::addColumn<QStringList>("joints");
        QTest::addColumn<int>("rows");
        QTest::addColumn<bool>("note");
        QTest::newRow("default: joint 5 moves") << QStringList{} << 4 << true;
        QTest::newRow("--joints 5") << QStringList{"--joints", "5"} << 4 << false;
        QTest::newRow("--joints 1,2,3,4,5") << QStringList{"--joints", "1,2,3,4,5"} << 20 << false;
    }
    void compareListsTheJointsThatMove()
    {
        QFETCH(QStringList, joints);
        QFETCH(int, rows);
        QFETCH(bool, note);
        // Table VII: only joint 5 moves, the others hold at home.
        const QStringList move = {"compare", "--from", "90,90,0,0,-101", "--to", "90,90,0,0,0.5", "--duration", "6"};
        const Run csv = runCli(move + joints + QStringList{"--format", "csv"});
        QCOMPARE(csv.exitCode, 0);
        QCOMPARE(int(csv.out.trimmed().count('\n')), rows);
        QCOMPARE(csv.err.contains("joints 1,2,3,4 do not move"), note);
        const Run json = runCli(move + joints + QStringList{"--format", "json"});
        QCOMPARE(spoonbot::test::curveOf(json.json()).value("metrics").toObject().value("joints").toArray().size(), rows / 4);
    }

    void badJointNumbersNameTheOption()
    {
        const Run run = runCli(QStringList{"compare", "--joints", "6"} + kPaperMove);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains("--joints item 1 is '6'; must be a joint number 1…5"), qPrintable(run.err));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCliFormats)
#include "tst_cli_formats.moc"
