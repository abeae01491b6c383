// spoonbot-cli cycle and via, run as a process: JSON values and exit codes.

#include "clirun.h"
#include "common/samplesjson.h"
#include "common/testmain.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest/QTest>

namespace {

using spoonbot::test::curveOf;
using spoonbot::test::runCli;
using spoonbot::test::sampleValue;
using Run = spoonbot::test::CliRun;

const QString kExample = QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json");

} // namespace

class TestCliCycle : public QObject
{
    Q_OBJECT

private slots:
    void cycleReportsPhasesAndMetrics()
    {
        const Run r = runCli({"cycle", "--poses", kExample, "--preset", "gentle", "--mode", "smooth", "--rate", "50",
                              "--format", "json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject curve = curveOf(r.json());
        const QJsonObject metrics = curve.value("metrics").toObject();
        QVERIFY(metrics.value("max_spill_angle_deg").toDouble(99) <= 10.0);
        QVERIFY(metrics.value("max_tilt_deg").toDouble(99) <= 5.0);
        QVERIFY(metrics.value("max_velocity_jump_deg_s").toDouble(99) < 1e-6);
        QVERIFY(metrics.value("max_acceleration_jump_deg_s2").toDouble(99) < 1e-6);
        QVERIFY(metrics.value("violations").toArray().isEmpty());
        const QJsonObject durations = metrics.value("phase_durations_s").toObject();
        QCOMPARE(durations.value("dwell").toDouble(), 2.0);
        QVERIFY(durations.value("approach").toDouble() > 1.0);
        double sum = 0.0;
        for (const QJsonValue &d : durations)
            sum += d.toDouble();
        QVERIFY(std::abs(sum - curve.value("duration_s").toDouble()) < 1e-9);

        const QJsonArray samples = curve.value("samples").toArray();
        QVERIFY(samples.size() > 50 * 8);
        const QJsonArray phases = metrics.value("phases").toArray();
        QCOMPARE(phases.first().toObject().value("phase").toString(), QStringLiteral("to_bowl"));
        QCOMPARE(phases.last().toObject().value("phase").toString(), QStringLiteral("return"));
        QCOMPARE(samples.first().toArray().size(), 1 + 4 * 5); // t_s, then q, v, a and j of five joints
        QVERIFY(!r.json().contains("hold_at_s"));
        QCOMPARE(r.json().value("preset").toString(), QStringLiteral("gentle"));

        // CSV names each sample's phase.
        const Run csv = runCli({"cycle", "--poses", kExample, "--preset", "gentle", "--mode", "smooth", "--rate", "50",
                                "--format", "csv"});
        const QList<QByteArray> lines = csv.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + samples.size());
        QVERIFY(lines.at(1).startsWith("cycle,to_bowl,0,"));
        QVERIFY(lines.last().startsWith("cycle,return,"));
    }

    void viaSmoothPassesTheWaypoints()
    {
        const Run r = runCli({"via", "--profile", "quintic", "--mode", "smooth", "--waypoints",
                              "0,90,0,0,-90;30,100,-30,10,-60;0,76,-69,-6,0", "--times", "1.5,2.5", "--rate", "100",
                              "--format", "json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject curve = curveOf(r.json());
        QCOMPARE(curve.value("duration_s").toDouble(), 4.0);
        QCOMPARE(curve.value("samples").toArray().size(), 401);
        QCOMPARE(sampleValue(r.json(), 150, "t_s"), 1.5);
        const QJsonArray phases = curve.value("metrics").toObject().value("phases").toArray();
        QCOMPARE(phases.at(1).toObject().value("phase").toString(), QStringLiteral("segment_2"));
        QCOMPARE(phases.at(1).toObject().value("start_s").toDouble(), 1.5);
        QVERIFY(std::abs(sampleValue(r.json(), 150, "q1_deg") - 30.0) < 1e-9);
        QVERIFY(std::abs(sampleValue(r.json(), 150, "v3_deg_s")) > 1.0);
        QVERIFY(curve.value("metrics").toObject().value("max_velocity_jump_deg_s").toDouble(99) < 1e-6);
    }

    void badInputExitsTwoWithTheReason_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("needle");
        QTest::newRow("missing poses file") << QStringList{"cycle", "--poses", "/nonexistent.json()", "--format", "json"}
                                            << "cannot read";
        QTest::newRow("unknown preset") << QStringList{"cycle", "--poses", kExample, "--preset", "turbo"} << "turbo";
        QTest::newRow("no such bowl") << QStringList{"cycle", "--poses", kExample, "--bowl", "2"} << "bowl 2 does not exist";
        QTest::newRow("via too fast") << QStringList{"via", "--waypoints", "0,90,0,0,-90;90,90,0,0,-90", "--times", "0.05"}
                                      << "velocity of joint 1";
        QTest::newRow("via outside limits") << QStringList{"via", "--waypoints", "0,90,0,0,-90;0,90,100,0,-90"}
                                            << "--waypoints[2] item 3 is 100 deg; joint 3 allows -90…90 deg";
        QTest::newRow("via one waypoint") << QStringList{"via", "--waypoints", "0,90,0,0,-90"} << "at least 2";
    }
    void badInputExitsTwoWithTheReason()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, needle);
        const Run r = runCli(arguments);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(needle), qPrintable(r.err));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestCliCycle)
#include "tst_cli_cycle.moc"
