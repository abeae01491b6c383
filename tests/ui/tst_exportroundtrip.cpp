// One schema: the engineering screen's CSV and JSON exports and spoonbot-cli's plan and
// compare outputs of the same move parse to the same numbers, to the last bit.

#include "app/clirun.h"
#include "common/samplesjson.h"
#include "common/testmain.h"

#include "engineering/engineeringscreen.h"
#include "robot/robotconfig.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest/QtTest>

using namespace spoonbot;
using spoonbot::test::runCli;

namespace {

//! The engineering screen's Table VII preset: joint 5 -101 -> 0.5 deg in 6 s, the others at home.
QStringList tableVIIMove()
{
    const JointVector home = defaultRobotModel().homeDeg;
    const auto joints = [&home](double q5) {
        return QStringLiteral("%1,%2,%3,%4,%5").arg(home[0]).arg(home[1]).arg(home[2]).arg(home[3]).arg(q5);
    };
    return {QStringLiteral("--from"), joints(-101.0), QStringLiteral("--to"), joints(0.5), QStringLiteral("--duration"),
            QStringLiteral("6")};
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

//! The CSV's rows of one curve, without its curve and phase columns, as numbers.
QList<QList<double>> csvRows(const QByteArray &csv, const QByteArray &curve)
{
    QList<QList<double>> rows;
    for (const QByteArray &line : csv.trimmed().split('\n').mid(1)) {
        const QList<QByteArray> cells = line.split(',');
        if (cells.first() != curve)
            continue;
        QList<double> row;
        for (const QByteArray &cell : cells.mid(2))
            row << cell.toDouble();
        rows << row;
    }
    return rows;
}

QList<QList<double>> jsonRows(const QJsonArray &samples)
{
    QList<QList<double>> rows;
    for (const QJsonValue &sample : samples) {
        QList<double> row;
        for (const QJsonValue &cell : sample.toArray())
            row << cell.toDouble();
        rows << row;
    }
    return rows;
}

} // namespace

class TestExportRoundTrip : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        EngineeringScreen screen(defaultRobotModel()); // opens on the Table VII preset
        QVERIFY(screen.exportCsv(m_dir.filePath("gui.csv")).ok());
        QVERIFY(screen.exportJson(m_dir.filePath("gui.json")).ok());
        m_guiCsv = readAll(m_dir.filePath("gui.csv"));
        m_guiJson = QJsonDocument::fromJson(readAll(m_dir.filePath("gui.json"))).object();
        QCOMPARE(m_guiJson["curves"].toArray().size(), 4);
    }

    void guiAndCliSamplesAgree_data()
    {
        QTest::addColumn<int>("curve");
        QTest::addColumn<QString>("profile");
        int index = 0;
        for (const char *profile : {"parabolic", "cubic", "septic", "nonic"})
            QTest::newRow(profile) << index++ << QString::fromLatin1(profile);
    }
    void guiAndCliSamplesAgree()
    {
        QFETCH(int, curve);
        QFETCH(QString, profile);
        const QStringList plan = QStringList{"plan", "--profile", profile, "--samples", "401"} + tableVIIMove();
        const test::CliRun csv = runCli(plan + QStringList{"--format", "csv"});
        const test::CliRun json = runCli(plan + QStringList{"--format", "json"});
        QVERIFY2(csv.exitCode == 0 && json.exitCode == 0, qPrintable(csv.err + json.err));

        const QJsonObject gui = m_guiJson["curves"][curve].toObject();
        const QJsonObject cli = test::curveOf(json.json());
        QCOMPARE(gui["label"].toString(), profile);
        QCOMPARE(json.json()["columns"], m_guiJson["columns"]);
        QCOMPARE(json.json()["units"], m_guiJson["units"]);
        const QList<QList<double>> guiRows = jsonRows(gui["samples"].toArray());
        QCOMPARE(guiRows.size(), 401);
        QCOMPARE(guiRows.first().size(), 21);
        // The same numbers in all four: GUI JSON, CLI JSON, GUI CSV, CLI CSV.
        QCOMPARE(jsonRows(cli["samples"].toArray()), guiRows);
        QCOMPARE(csvRows(m_guiCsv, profile.toUtf8()), guiRows);
        QCOMPARE(csvRows(csv.out, profile.toUtf8()), guiRows);
        // And the same metrics, an unbounded peak null in both.
        QCOMPARE(cli["metrics"].toObject(), gui["metrics"].toObject());
        QCOMPARE(cli["duration_s"].toDouble(), 6.0);
    }

    void cliCompareHasTheGuiMetrics()
    {
        const test::CliRun compare = runCli(QStringList{"compare", "--profiles", "parabolic,cubic,septic,nonic",
                                                        "--joints", "1,2,3,4,5", "--format", "json"}
                                            + tableVIIMove());
        QVERIFY2(compare.exitCode == 0, qPrintable(compare.err));
        QCOMPARE(compare.json()["schema"].toString(), QStringLiteral("spoonbot.metrics/1"));
        for (int curve = 0; curve < 4; ++curve) {
            const QJsonObject gui = m_guiJson["curves"][curve].toObject();
            const QJsonObject cli = test::curveOf(compare.json(), curve);
            QCOMPARE(cli["label"], gui["label"]);
            QCOMPARE(cli["metrics"].toObject(), gui["metrics"].toObject());
        }
        QVERIFY(test::jointMetrics(compare.json(), 5, 0)["peak_acceleration_deg_s2"].isNull());
    }

    void cliCompareCsvHasTheGuiPeaks()
    {
        const test::CliRun csv = runCli(QStringList{"compare", "--profiles", "parabolic,cubic,septic,nonic", "--joints", "5",
                                                    "--format", "csv"}
                                        + tableVIIMove());
        QVERIFY2(csv.exitCode == 0, qPrintable(csv.err));
        const QList<QByteArray> lines = csv.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 4);
        const QList<QByteArray> header = lines.first().split(',');
        const auto cell = [&](int row, const char *column) { return lines.at(row + 1).split(',').at(header.indexOf(column)); };
        // An empty cell where the GUI's JSON has null, else the same double.
        const auto same = [](const QByteArray &text, const QJsonValue &value) {
            return value.isNull() ? text.isEmpty() : !text.isEmpty() && text.toDouble() == value.toDouble();
        };
        for (int curve = 0; curve < 4; ++curve) {
            const QJsonObject gui = test::jointMetrics(m_guiJson, 5, curve);
            QCOMPARE(cell(curve, "curve"), m_guiJson["curves"][curve]["label"].toString().toUtf8());
            for (const char *key : {"peak_velocity_deg_s", "peak_acceleration_deg_s2", "peak_jerk_deg_s3"})
                QVERIFY2(same(cell(curve, key), gui[key]), key);
            QVERIFY(same(cell(curve, "v_end_deg_s"), gui["end"]["v_deg_s"]));
            QVERIFY(same(cell(curve, "a_start_deg_s2"), gui["start"]["a_deg_s2"]));
        }
    }

private:
    QTemporaryDir m_dir;
    QByteArray m_guiCsv;
    QJsonObject m_guiJson;
};

SPOONBOT_TEST_MAIN_GUI(TestExportRoundTrip)
#include "tst_exportroundtrip.moc"
