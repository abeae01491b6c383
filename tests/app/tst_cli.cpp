// Runs the built spoonbot-cli and checks its outputs, formats and exit codes.

#include "clirun.h"
#include "common/samplesjson.h"
#include "common/testmain.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest/QTest>

namespace {

using spoonbot::test::curveOf;
using spoonbot::test::jointMetrics;
using spoonbot::test::runCli;
using spoonbot::test::sampleValue;
using Run = spoonbot::test::CliRun;

QJsonObject runJson(const QStringList &arguments)
{
    const Run run = runCli(arguments + QStringList{QStringLiteral("--format"), QStringLiteral("json")});
    if (run.exitCode != 0)
        qWarning("stderr: %s", qPrintable(run.err));
    QJsonParseError error;
    const QJsonDocument document = QJsonDocument::fromJson(run.out, &error);
    if (error.error != QJsonParseError::NoError)
        qWarning("not JSON: %s", run.out.constData());
    return document.object();
}

// The paper's move (Table IV initial and final angles); joint 5 is Table VII's -101 -> 0.5.
const QStringList kPaperMove = {QStringLiteral("--from"), QStringLiteral("-12.5,120,0.5,0.5,-101"),
                                QStringLiteral("--to"), QStringLiteral("0.5,76,-69,-6,0.5"),
                                QStringLiteral("--duration"), QStringLiteral("6")};

double at(const QJsonValue &array, int index)
{
    return array.toArray().at(index).toDouble();
}

} // namespace

class TestCli : public QObject
{
    Q_OBJECT

private slots:
    void versionAndHelp()
    {
        const Run version = runCli({QStringLiteral("--version")});
        QCOMPARE(version.exitCode, 0);
        QVERIFY(version.out.startsWith("spoonbot-cli "));
        const Run help = runCli({QStringLiteral("--help")});
        QCOMPARE(help.exitCode, 0);
        for (const char *command : {"fk", "ik", "plan", "coeffs", "compare"})
            QVERIFY2(help.out.contains(command), command);
    }

    void subcommandHelpNamesTheSubcommand_data()
    {
        QTest::addColumn<QString>("command");
        for (const char *command : {"fk", "ik", "plan", "coeffs", "compare", "ports", "run", "cycle", "via", "flash"})
            QTest::newRow(command) << QString::fromLatin1(command);
    }

    void subcommandHelpNamesTheSubcommand()
    {
        // The man page is written from this text: a build path in it would be wrong everywhere.
        QFETCH(QString, command);
        const Run help = runCli({command, QStringLiteral("--help")});
        QCOMPARE(help.exitCode, 0);
        const QByteArray usage = help.out.left(help.out.indexOf('\n'));
        QCOMPARE(usage, QByteArray("Usage: spoonbot-cli " + command.toLatin1() + " [options]"));
    }

    void fkOfTableTwoInitialAngles()
    {
        // DH product of Table II's initial angles (pi, pi/2, 0, 0, -pi/2): the paper's eq. (10)
        // misprints the position as (-130, 0, -320).
        const QJsonObject fk = runJson({QStringLiteral("fk"), QStringLiteral("--joints"), QStringLiteral("180,90,0,0,-90")});
        QVERIFY(qAbs(at(fk[QStringLiteral("position_mm")], 0) - -80.0) < 1e-9);
        QVERIFY(qAbs(at(fk[QStringLiteral("position_mm")], 1)) < 1e-9);
        QVERIFY(qAbs(at(fk[QStringLiteral("position_mm")], 2) - -310.0) < 1e-9);
        const QJsonArray rotation = fk[QStringLiteral("rotation")].toArray();
        QCOMPARE(rotation.size(), 3);
        for (const QJsonValue &row : rotation)
            QCOMPARE(row.toArray().size(), 3);
        QVERIFY(fk[QStringLiteral("pitch_deg")].isDouble());
    }

    void ikRoundTripsThroughFk()
    {
        const QString joints = QStringLiteral("10,100,-40,-20,-30");
        const QJsonObject fk = runJson({QStringLiteral("fk"), QStringLiteral("--joints"), joints});
        const QJsonArray p = fk[QStringLiteral("position_mm")].toArray();
        const QString position = QStringLiteral("%1,%2,%3").arg(p[0].toDouble(), 0, 'g', 17).arg(p[1].toDouble(), 0, 'g', 17).arg(p[2].toDouble(), 0, 'g', 17);
        const QString pitch = QString::number(fk[QStringLiteral("pitch_deg")].toDouble(), 'g', 17);
        const QJsonObject ik = runJson({QStringLiteral("ik"), QStringLiteral("--position"), position,
                                        QStringLiteral("--pitch"), pitch, QStringLiteral("--seed"), joints});
        QVERIFY(ik[QStringLiteral("residual_mm")].toDouble() < 1e-6);
        QStringList solved;
        for (const QJsonValue &value : ik[QStringLiteral("joints_deg")].toArray())
            solved << QString::number(value.toDouble(), 'g', 17);
        QCOMPARE(solved.size(), 5);
        const QJsonObject back = runJson({QStringLiteral("fk"), QStringLiteral("--joints"), solved.join(QLatin1Char(','))});
        for (int i = 0; i < 3; ++i)
            QVERIFY(qAbs(at(back[QStringLiteral("position_mm")], i) - p[i].toDouble()) < 1e-6);
    }

    void planReproducesTableSeven_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<double>("vMiddle");
        QTest::addColumn<double>("vEnd");
        QTest::addColumn<double>("aStart");
        QTest::addColumn<double>("peakV");
        // Joint 5: delta = 101.5 deg in 6 s (paper Table VII, exact closed forms).
        QTest::newRow("parabolic") << "parabolic" << 101.5 / 6.0 << 2 * 101.5 / 6.0 << 2 * 101.5 / 36.0 << 2 * 101.5 / 6.0;
        QTest::newRow("cubic") << "cubic" << 1.5 * 101.5 / 6.0 << 0.0 << 6 * 101.5 / 36.0 << 1.5 * 101.5 / 6.0;
        QTest::newRow("septic") << "septic" << 2.1875 * 101.5 / 6.0 << 0.0 << 0.0 << 2.1875 * 101.5 / 6.0;
        QTest::newRow("nonic") << "nonic" << 315.0 / 128.0 * 101.5 / 6.0 << 0.0 << 0.0 << 315.0 / 128.0 * 101.5 / 6.0;
    }

    void planReproducesTableSeven()
    {
        QFETCH(QString, profile);
        QFETCH(double, vMiddle);
        QFETCH(double, vEnd);
        QFETCH(double, aStart);
        QFETCH(double, peakV);
        const QJsonObject plan = runJson(QStringList{QStringLiteral("plan"), QStringLiteral("--profile"), profile,
                                                     QStringLiteral("--at"), QStringLiteral("0,3,6")} + kPaperMove);
        QCOMPARE(plan[QStringLiteral("schema")].toString(), QStringLiteral("spoonbot.samples/1"));
        QCOMPARE(plan[QStringLiteral("units")][QStringLiteral("v")].toString(), QStringLiteral("deg/s"));
        const QJsonObject curve = curveOf(plan);
        QCOMPARE(curve[QStringLiteral("profile")].toString(), profile);
        QCOMPARE(curve[QStringLiteral("duration_s")].toDouble(), 6.0);
        QCOMPARE(curve[QStringLiteral("samples")].toArray().size(), 3);
        QCOMPARE(sampleValue(plan, 1, QStringLiteral("t_s")), 3.0);
        QVERIFY(qAbs(sampleValue(plan, 0, QStringLiteral("q5_deg")) - -101.0) < 1e-9);
        QVERIFY(qAbs(sampleValue(plan, 2, QStringLiteral("q5_deg")) - 0.5) < 1e-9);
        QVERIFY(qAbs(sampleValue(plan, 0, QStringLiteral("v5_deg_s"))) < 1e-9);
        QVERIFY(qAbs(sampleValue(plan, 1, QStringLiteral("v5_deg_s")) - vMiddle) < 1e-9);
        QVERIFY(qAbs(sampleValue(plan, 2, QStringLiteral("v5_deg_s")) - vEnd) < 1e-9);
        QVERIFY(qAbs(sampleValue(plan, 0, QStringLiteral("a5_deg_s2")) - aStart) < 1e-9);
        QVERIFY(qAbs(jointMetrics(plan, 5)[QStringLiteral("peak_velocity_deg_s")].toDouble() - peakV) < 1e-6);
        QCOMPARE(curve[QStringLiteral("metrics")][QStringLiteral("joints")].toArray().size(), 5);
    }

    void planCsvHasHeaderAndRows()
    {
        const Run run = runCli(QStringList{QStringLiteral("plan"), QStringLiteral("--profile"), QStringLiteral("quintic"),
                                           QStringLiteral("--rate"), QStringLiteral("10"), QStringLiteral("--format"),
                                           QStringLiteral("csv")} + kPaperMove);
        QCOMPARE(run.exitCode, 0);
        const QList<QByteArray> lines = run.out.trimmed().split('\n');
        QCOMPARE(lines.first(), QByteArray("curve,phase,t_s,q1_deg,q2_deg,q3_deg,q4_deg,q5_deg,v1_deg_s,v2_deg_s,v3_deg_s,"
                                           "v4_deg_s,v5_deg_s,a1_deg_s2,a2_deg_s2,a3_deg_s2,a4_deg_s2,a5_deg_s2,"
                                           "j1_deg_s3,j2_deg_s3,j3_deg_s3,j4_deg_s3,j5_deg_s3"));
        QCOMPARE(lines.size(), 1 + 61); // 0, 0.1, ..., 6.0
        const QList<QByteArray> last = lines.last().split(',');
        QCOMPARE(last.size(), 23);
        QCOMPARE(last.at(0), QByteArray("quintic"));
        QCOMPARE(last.at(1), QByteArray("move"));
        QCOMPARE(last.at(2).toDouble(), 6.0);
        QCOMPARE(last.at(7).toDouble(), 0.5); // q5_deg at T
    }

    void planFromLimitsTouchesTheBindingLimit()
    {
        const QJsonObject plan = runJson({QStringLiteral("plan"), QStringLiteral("--profile"), QStringLiteral("septic"),
                                          QStringLiteral("--from"), QStringLiteral("0,90,0,0,0"), QStringLiteral("--to"),
                                          QStringLiteral("0,90,0,0,40"), QStringLiteral("--vmax"), QStringLiteral("100,100,100,100,30"),
                                          QStringLiteral("--amax"), QStringLiteral("1000,1000,1000,1000,1000"),
                                          QStringLiteral("--jmax"), QStringLiteral("1e5,1e5,1e5,1e5,1e5"), QStringLiteral("--rate"), QStringLiteral("5")});
        // Velocity binds: T = 2.1875 * 40 / 30 s.
        QVERIFY(qAbs(curveOf(plan)[QStringLiteral("duration_s")].toDouble() - 2.1875 * 40.0 / 30.0) < 1e-6);
        QVERIFY(qAbs(jointMetrics(plan, 5)[QStringLiteral("peak_velocity_deg_s")].toDouble() - 30.0) < 1e-6);
    }

    void coeffsMatchTableFour()
    {
        const QJsonObject coeffs = runJson(QStringList{QStringLiteral("coeffs"), QStringLiteral("--profile"), QStringLiteral("septic")} + kPaperMove);
        const QJsonArray joint5 = coeffs[QStringLiteral("joints")].toArray().at(4)[QStringLiteral("coefficients")].toArray();
        QCOMPARE(joint5.size(), 8);
        const double d = 101.5;
        const double expected[] = {-101, 0, 0, 0, 35 * d / 1296.0, -84 * d / 7776.0, 70 * d / 46656.0, -20 * d / 279936.0};
        for (int k = 0; k < 8; ++k)
            QVERIFY2(qAbs(joint5[k].toDouble() - expected[k]) < 1e-9 * (1 + qAbs(expected[k])), qPrintable(QString::number(k)));
        // The paper prints e = 2.72, f = -1.09, g = 0.15, h = -0.0072.
        QCOMPARE(qRound(joint5[4].toDouble() * 100), 274);
    }

    void compareListsEveryProfileAndJoint()
    {
        const QJsonObject compare = runJson(QStringList{QStringLiteral("compare"), QStringLiteral("--profiles"),
                                                        QStringLiteral("parabolic,cubic,septic,nonic")} + kPaperMove);
        QCOMPARE(compare[QStringLiteral("schema")].toString(), QStringLiteral("spoonbot.metrics/1"));
        QCOMPARE(compare[QStringLiteral("curves")].toArray().size(), 4);
        const QJsonObject cubic5 = jointMetrics(compare, 5, 1);
        QVERIFY(qAbs(cubic5[QStringLiteral("start")][QStringLiteral("a_deg_s2")].toDouble() - 16.9166667) < 1e-6);
        QVERIFY(qAbs(cubic5[QStringLiteral("end")][QStringLiteral("a_deg_s2")].toDouble() + 16.9166667) < 1e-6);
        const QJsonObject septic5 = jointMetrics(compare, 5, 2);
        QVERIFY(qAbs(septic5[QStringLiteral("peak_velocity_deg_s")].toDouble() - 37.0052083) < 1e-6);
        QVERIFY(qAbs(septic5[QStringLiteral("peak_velocity_t_s")].toDouble() - 3.0) < 1e-6);

        const Run text = runCli(QStringList{QStringLiteral("compare")} + kPaperMove);
        QCOMPARE(text.exitCode, 0);
        QVERIFY(text.out.contains("septic"));
        QVERIFY(text.out.contains("37.005"));
    }

    void runExecutesOnTheSimulatedRobot_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<double>("durationS");
        QTest::newRow("move") << QStringList{QStringLiteral("--from"), QStringLiteral("90,90,0,0,-90"), QStringLiteral("--to"),
                                             QStringLiteral("80,100,-10,0,-80"), QStringLiteral("--duration"), QStringLiteral("1")}
                              << 1.0;
        QTest::newRow("cycle") << QStringList{QStringLiteral("--cycle"), QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json"),
                                              QStringLiteral("--preset"), QStringLiteral("fast")}
                               << -1.0;
    }

    void runExecutesOnTheSimulatedRobot()
    {
        QFETCH(QStringList, arguments);
        QFETCH(double, durationS);
        const Run run = runCli(QStringList{QStringLiteral("run"), QStringLiteral("--port"), QStringLiteral("sim")} + arguments);
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY(run.err.contains(QStringLiteral("connected to Simulated robot")));
        QVERIFY(run.err.contains(QStringLiteral("100.0 %")));
        QVERIFY(run.out.contains("underruns: 0\n"));
        QVERIFY(run.out.contains("crc_errors: 0\n"));
        QVERIFY(run.out.contains("max_tracking_error_deg: 0.000"));
        if (durationS > 0)
            QVERIFY(run.out.contains(QByteArray("duration_s: ") + QByteArray::number(durationS, 'f', 3)));
    }

    void badInputExitsTwoAndNamesTheField_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("no command") << QStringList{} << "Usage";
        QTest::newRow("unknown command") << QStringList{QStringLiteral("fly")} << "unknown command 'fly'";
        QTest::newRow("three joints") << QStringList{QStringLiteral("fk"), QStringLiteral("--joints"), QStringLiteral("1,2,3")} << "--joints has 3 values";
        QTest::newRow("not a number") << QStringList{QStringLiteral("fk"), QStringLiteral("--joints"), QStringLiteral("1,2,x,4,5")} << "--joints item 3 is 'x'";
        QTest::newRow("format") << QStringList{QStringLiteral("fk"), QStringLiteral("--joints"), QStringLiteral("0,90,0,0,0"), QStringLiteral("--format"), QStringLiteral("xml")} << "--format is 'xml'";
        QTest::newRow("unreachable") << QStringList{QStringLiteral("ik"), QStringLiteral("--position"), QStringLiteral("900,0,0")} << "out_of_reach";
        QTest::newRow("profile") << (QStringList{QStringLiteral("plan"), QStringLiteral("--profile"), QStringLiteral("bogus")} + kPaperMove) << "bogus";
        QTest::newRow("duration") << QStringList{QStringLiteral("plan"), QStringLiteral("--from"), QStringLiteral("0,90,0,0,0"), QStringLiteral("--to"), QStringLiteral("0,90,0,0,10"), QStringLiteral("--duration"), QStringLiteral("-1")} << "duration";
        QTest::newRow("missing goal") << QStringList{QStringLiteral("plan"), QStringLiteral("--from"), QStringLiteral("0,90,0,0,0")} << "--to is required";
        QTest::newRow("robot file") << QStringList{QStringLiteral("fk"), QStringLiteral("--joints"), QStringLiteral("0,90,0,0,0"), QStringLiteral("--robot"), QStringLiteral("/nonexistent/robot.json")} << "/nonexistent/robot.json";
    }

    void badInputExitsTwoAndNamesTheField()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run run = runCli(arguments);
        QCOMPARE(run.exitCode, 2);
        QVERIFY2(run.err.contains(message) || QString::fromUtf8(run.out).contains(message), qPrintable(run.err));
    }

    void contractRefusesWithFieldValueAndUnit_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("value");
        QTest::addColumn<QString>("unit");
        const QString from = QStringLiteral("--from");
        const QString to = QStringLiteral("--to");
        const QString duration = QStringLiteral("--duration");
        const QStringList move{from, QStringLiteral("0,90,0,0,0"), to, QStringLiteral("0,90,0,0,10")};
        const QStringList simMove{QStringLiteral("run"), QStringLiteral("--port"), QStringLiteral("sim"), from,
                                  QStringLiteral("90,90,0,0,-90"), to, QStringLiteral("90,90,0,0,-60")};
        const auto five = [](const char *value) { return QStringList(5, QString::fromLatin1(value)).join(QLatin1Char(',')); };
        QTest::newRow("fk huge angle") << QStringList{"fk", "--joints", "1e308,90,0,0,0"} << "--joints item 1" << "1e+308" << "deg";
        QTest::newRow("fk outside joint 2") << QStringList{"fk", "--joints", "0,200,0,0,0"} << "joint 2 allows 0…180" << "200" << "--no-limits";
        QTest::newRow("fk no-limits absurd") << QStringList{"fk", "--joints", "5000,90,0,0,0", "--no-limits"} << "--joints item 1" << "5000" << "deg";
        QTest::newRow("ik huge position") << QStringList{"ik", "--position", "1e308,0,0"} << "--position item 1" << "1e+308" << "mm";
        QTest::newRow("ik pitch") << QStringList{"ik", "--position", "150,0,-250", "--pitch", "1e9"} << "--pitch" << "1e+09" << "deg";
        QTest::newRow("ik seed outside") << QStringList{"ik", "--position", "150,0,-250", "--seed", "0,90,0,0,90"} << "--seed item 5" << "90" << "deg";
        QTest::newRow("plan before 0") << (QStringList{"plan", duration, "1", "--at", "-1,0.5"} + move) << "--at item 1" << "-1" << "s";
        QTest::newRow("plan after T") << (QStringList{"plan", duration, "1", "--at", "0,100"} + move) << "--at item 2" << "100" << "s";
        QTest::newRow("plan tiny duration") << (QStringList{"plan", duration, "1e-12"} + move) << "--duration" << "1e-12" << "s";
        QTest::newRow("plan huge duration") << (QStringList{"plan", duration, "1e9"} + move) << "--duration" << "1e+09" << "s";
        QTest::newRow("plan tiny jerk limit") << (QStringList{"plan", "--jmax", five("1e-300")} + move) << "--jmax item 1" << "1e-300" << "deg/s^3";
        QTest::newRow("plan negative velocity limit") << (QStringList{"plan", "--vmax", five("-5")} + move) << "--vmax item 1" << "-5" << "deg/s";
        QTest::newRow("plan hours long") << QStringList{"plan", from, "0,90,0,0,-135", to, "0,90,0,0,45", "--vmax", five("0.1")}
                                         << "--vmax" << "3937.5" << "s";
        QTest::newRow("plan huge start velocity") << (QStringList{"plan", "--profile", "nonic", duration, "2", "--v0", "1e300,0,0,0,0"} + move)
                                                  << "--v0 item 1" << "1e+300" << "deg/s";
        QTest::newRow("plan start outside") << QStringList{"plan", from, "0,200,0,0,0", to, "0,90,0,0,0"} << "--from item 2" << "200" << "deg";
        QTest::newRow("plan rate") << (QStringList{"plan", "--rate", "0"} + move) << "--rate" << "0" << "Hz";
        QTest::newRow("coeffs goal outside") << QStringList{"coeffs", from, "0,90,0,0,0", to, "0,90,0,0,60"} << "--to item 5" << "60" << "deg";
        QTest::newRow("compare tiny duration") << (QStringList{"compare", duration, "0.001"} + move) << "--duration" << "0.001" << "s";
        QTest::newRow("cycle bowl 0") << QStringList{"cycle", "--poses", SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json", "--bowl", "0"}
                                      << "--bowl" << "'0'" << "bowl number, 1 or more";
        QTest::newRow("cycle rate") << QStringList{"cycle", "--poses", SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json", "--rate", "-50"}
                                    << "--rate" << "-50" << "Hz";
        QTest::newRow("via tiny segment") << QStringList{"via", "--waypoints", "0,90,0,0,-90;10,90,0,0,-90", "--times", "1e-12"}
                                          << "--times item 1" << "1e-12" << "s";
        QTest::newRow("flash missing hex") << QStringList{"flash", "--port", "/dev/null", "--hex", "/nonexistent/firmware.hex"}
                                           << "--hex" << "/nonexistent/firmware.hex" << "does not exist";
        QTest::newRow("run tiny duration") << (simMove + QStringList{duration, "1e-12"}) << "--duration" << "1e-12" << "s";
        QTest::newRow("run no motion") << QStringList{"run", "--port", "sim", from, "90,90,0,0,-90", to, "90,90,0,0,-90"}
                                       << "servo period" << "0.02" << "s";
        QTest::newRow("run poly:2 ends moving") << (simMove + QStringList{"--profile", "poly:2", duration, "2"})
                                                << "joint 5 after the last setpoint" << "a plan must end at rest" << "deg/s^3";
        QTest::newRow("run end velocity") << (simMove + QStringList{"--vf", "0,0,0,0,10", duration, "2"})
                                          << "joint 5 after the last setpoint" << "a plan must end at rest" << "deg/s^3";
        QTest::newRow("run start velocity") << (simMove + QStringList{"--v0", "0,0,0,0,10", duration, "2"})
                                            << "joint 5 in its first step from rest: jerk" << "15000" << "deg/s^3";
        // The gate checks the stream's rates against the robot's limits, whatever the plan's own.
        QTest::newRow("run above robot acceleration") << (simMove + QStringList{"--amax", five("1e5"), "--jmax", five("1e7")})
                                                      << "joint 5 in its first step from rest: acceleration" << "1500" << "deg/s^2";
    }

    void contractRefusesWithFieldValueAndUnit()
    {
        // Every refusal is bad input (exit 2) and says which option, what value and in what unit.
        QFETCH(QStringList, arguments);
        QFETCH(QString, field);
        QFETCH(QString, value);
        QFETCH(QString, unit);
        const Run run = runCli(arguments);
        QVERIFY2(run.exitCode == 2, qPrintable(QStringLiteral("exit %1: %2").arg(run.exitCode).arg(run.err)));
        for (const QString &part : {field, value, unit})
            QVERIFY2(run.err.contains(part), qPrintable(QStringLiteral("'%1' not in: %2").arg(part, run.err)));
    }

    void noLimitsComputesOutsideTheJointRanges()
    {
        // Joint 2 at 200 deg: 20 deg past straight up, the arm's plane turned by joint 1 = 0.
        const QJsonObject fk = runJson({QStringLiteral("fk"), QStringLiteral("--joints"), QStringLiteral("0,200,0,0,0"),
                                        QStringLiteral("--no-limits")});
        QVERIFY(qAbs(at(fk[QStringLiteral("position_mm")], 0) - -413.4647531457997) < 1e-9);
        QVERIFY(qAbs(at(fk[QStringLiteral("position_mm")], 2) - 200.48886306329422) < 1e-9);
        const QJsonObject plan = runJson({QStringLiteral("plan"), QStringLiteral("--from"), QStringLiteral("0,90,0,0,0"),
                                          QStringLiteral("--to"), QStringLiteral("0,200,0,0,0"), QStringLiteral("--duration"),
                                          QStringLiteral("2"), QStringLiteral("--at"), QStringLiteral("2"), QStringLiteral("--no-limits")});
        QCOMPARE(sampleValue(plan, 0, QStringLiteral("q2_deg")), 200.0);
    }

    void evenPolynomialSaysWhichEndConditionIsFree_data()
    {
        QTest::addColumn<QString>("profile");
        QTest::addColumn<QString>("note");
        QTest::newRow("poly:2") << "poly:2" << "poly:2 leaves the end velocity free";
        QTest::newRow("parabolic") << "parabolic" << "poly:2 leaves the end velocity free";
        QTest::newRow("poly:4") << "poly:4" << "poly:4 leaves the end acceleration free";
        QTest::newRow("poly:6") << "poly:6" << "poly:6 leaves the end jerk free";
        QTest::newRow("poly:10") << "poly:10" << "poly:10 leaves the end derivative 5 free";
        QTest::newRow("quintic") << "quintic" << "";
    }

    void evenPolynomialSaysWhichEndConditionIsFree()
    {
        QFETCH(QString, profile);
        QFETCH(QString, note);
        for (const QString &command : {QStringLiteral("plan"), QStringLiteral("coeffs")}) {
            const QStringList arguments = QStringList{command, QStringLiteral("--profile"), profile} + kPaperMove;
            const Run text = runCli(arguments);
            QCOMPARE(text.exitCode, 0);
            QCOMPARE(text.out.contains("note: " + note.toUtf8() + '\n'), !note.isEmpty());
            const QJsonObject json = runJson(arguments);
            QCOMPARE((command == QLatin1String("plan") ? curveOf(json) : json)[QStringLiteral("note")].toString(), note);
        }
    }

    void bowlNumbersAreOneBased()
    {
        // The Feed screen says "Bowl 1" for the poses file's first (index 0) bowl.
        const QString poses = QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json");
        const Run first = runCli({QStringLiteral("cycle"), QStringLiteral("--poses"), poses, QStringLiteral("--bowl"), QStringLiteral("1")});
        QVERIFY2(first.exitCode == 0, qPrintable(first.err));
        const Run second = runCli({QStringLiteral("cycle"), QStringLiteral("--poses"), poses, QStringLiteral("--bowl"), QStringLiteral("2")});
        QCOMPARE(second.exitCode, 2);
        QVERIFY2(second.err.contains(QStringLiteral("bowl 2 does not exist; there are 1")), qPrintable(second.err));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCli)
#include "tst_cli.moc"
