// The engineering screen driven as an engineer would: the Table VII preset, replanning on
// an edit, violations, via paths in stop and smooth mode, exports, measured vs planned.

#include "common/testmain.h"

#include "compare/comparisonmodel.h"
#include "engineering/curvecharts.h"
#include "engineering/engineeringscreen.h"
#include "engineering/exportname.h"
#include "engineering/measuredview.h"
#include "engineering/metricstable.h"
#include "robot/robotconfig.h"

#include <QCheckBox>
#include <QDate>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest/QtTest>

// The signal argument is copied into QSignalSpy's QVariant list.
Q_DECLARE_METATYPE(spoonbot::ExecutablePlan)

using namespace spoonbot;

namespace {

template <typename W>
W *childNamed(QWidget &root, const QString &accessibleName)
{
    for (W *w : root.findChildren<W *>())
        if (w->accessibleName() == accessibleName)
            return w;
    return nullptr;
}

double cellNumber(const MetricsTable &table, const QString &label, int column)
{
    const int row = table.rowOf(label, 4);
    return row < 0 ? qQNaN() : table.item(row, column)->text().toDouble();
}

} // namespace

class TestEngineering : public QObject
{
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void tableVIIShowsFourProfilesOnEveryChart_data()
    {
        QTest::addColumn<int>("quantity");
        QTest::newRow("position") << int(Quantity::Position);
        QTest::newRow("velocity") << int(Quantity::Velocity);
        QTest::newRow("acceleration") << int(Quantity::Acceleration);
        QTest::newRow("jerk") << int(Quantity::Jerk);
    }
    void tableVIIShowsFourProfilesOnEveryChart()
    {
        QFETCH(int, quantity);
        EngineeringScreen screen(defaultRobotModel());
        const QList<QLineSeries *> series = screen.charts().visibleSeries(static_cast<Quantity>(quantity));
        QStringList names;
        for (QLineSeries *s : series) {
            names << s->name();
            QCOMPARE(s->count(), ComparisonPlanner::kChartSamples);
        }
        QCOMPARE(names, (QStringList{"parabolic J5", "cubic J5", "septic J5", "nonic J5"}));
    }

    void tableVIIValuesInMetricsTable_data()
    {
        QTest::addColumn<QString>("curve");
        QTest::addColumn<int>("column");
        QTest::addColumn<double>("paper");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("septic peak v") << "septic" << int(MetricsTable::PeakVelocityColumn) << 37.0 << 0.05;
        QTest::newRow("septic peak at T/2") << "septic" << int(MetricsTable::PeakVelocityTimeColumn) << 3.0 << 1e-3;
        QTest::newRow("nonic peak v") << "nonic" << int(MetricsTable::PeakVelocityColumn) << 41.6 << 0.05;
        QTest::newRow("cubic v(T/2)") << "cubic" << int(MetricsTable::VelocityMiddleColumn) << 25.4 << 0.05;
        QTest::newRow("cubic a(0)") << "cubic" << int(MetricsTable::AccelStartColumn) << 16.9 << 0.05;
        QTest::newRow("cubic a(T)") << "cubic" << int(MetricsTable::AccelEndColumn) << -16.9 << 0.05;
        QTest::newRow("parabolic a(0)") << "parabolic" << int(MetricsTable::AccelStartColumn) << 5.64 << 0.005;
        QTest::newRow("parabolic a(T/2)") << "parabolic" << int(MetricsTable::AccelMiddleColumn) << 5.64 << 0.005;
        QTest::newRow("parabolic v(T)") << "parabolic" << int(MetricsTable::VelocityEndColumn) << 33.8 << 0.05;
        QTest::newRow("septic v(T)") << "septic" << int(MetricsTable::VelocityEndColumn) << 0.0 << 1e-9;
    }
    void tableVIIValuesInMetricsTable()
    {
        QFETCH(QString, curve);
        QFETCH(int, column);
        QFETCH(double, paper);
        QFETCH(double, tolerance);
        EngineeringScreen screen(defaultRobotModel());
        const double shown = cellNumber(screen.metricsTable(), curve, column);
        QVERIFY2(std::abs(shown - paper) <= tolerance, qPrintable(QString("%1 shows %2, paper %3").arg(curve).arg(shown).arg(paper)));
    }

    void editingTheDurationReplansAfterTheDebounce()
    {
        EngineeringScreen screen(defaultRobotModel());
        QSignalSpy replanned(&screen.comparison(), &ComparisonModel::replanned);
        auto *duration = childNamed<QDoubleSpinBox>(screen, "Duration [s]");
        QVERIFY(duration);
        duration->setValue(3.0);
        duration->setValue(2.0);
        QVERIFY(replanned.wait(2000));
        QCOMPARE(replanned.count(), 1); // both edits, one replan
        // Rest-to-rest septic: peak 2.1875 * 101.5 / 2 deg/s.
        QCOMPARE(cellNumber(screen.metricsTable(), "septic", MetricsTable::PeakVelocityColumn), 111.02);
    }

    void aTooShortMoveHighlightsTheBrokenLimit()
    {
        EngineeringScreen screen(defaultRobotModel());
        auto *duration = childNamed<QDoubleSpinBox>(screen, "Duration [s]");
        duration->setValue(0.5); // septic peak a = 7.513 * 101.5 / 0.25 = 3050 deg/s^2 > 1500
        screen.comparison().replanNow();
        const MetricsTable &table = screen.metricsTable();
        const int row = table.rowOf("septic", 4);
        QVERIFY(row >= 0);
        QTableWidgetItem *accel = table.item(row, MetricsTable::PeakAccelColumn);
        QCOMPARE(accel->background().color(), MetricsTable::violationColour());
        QVERIFY2(accel->toolTip().contains("acceleration of joint 5"), qPrintable(accel->toolTip()));
        QVERIFY(table.item(row, MetricsTable::LimitsColumn)->text().contains("acceleration"));
        // 6 s stays within every limit: not highlighted.
        duration->setValue(6.0);
        screen.comparison().replanNow();
        QCOMPARE(table.item(table.rowOf("septic", 4), MetricsTable::LimitsColumn)->text(), QString("within"));
    }

    void viaPoseComparesStopProfilesAndTheSmoothPath()
    {
        EngineeringScreen screen(defaultRobotModel());
        JointVector via = defaultRobotModel().homeDeg;
        via[4] = -40.0;
        screen.setSavedPoses({{"Bowl 1", via}});
        auto *list = childNamed<QListWidget>(screen, "Via poses");
        QVERIFY(list);
        QCOMPARE(list->count(), 1);
        list->item(0)->setCheckState(Qt::Checked);
        screen.comparison().replanNow();
        const auto &curves = screen.comparison().curves();
        QCOMPARE(curves.size(), std::size_t(5));
        QCOMPARE(curves.back().label, QString("smooth (min-jerk)"));
        QVERIFY(curves.back().ok());
        // The paper's parabolic does not stop, so it cannot stop at a via pose: refused, with the reason.
        QCOMPARE(curves.front().label, QString("parabolic (stop)"));
        QVERIFY(!curves.front().ok());
        QVERIFY(screen.metricsTable().item(0, MetricsTable::JointColumn)->text().startsWith("not planned"));
        // Septic in stop mode passes the via pose at rest, halfway in time (equal split).
        const ComparisonCurve &septic = curves[2];
        QCOMPARE(septic.label, QString("septic (stop)"));
        const JointState atVia = septic.plan.at(3.0);
        QVERIFY(std::abs(atVia.q[4] + 40.0) < 1e-9);
        QVERIFY(std::abs(atVia.v[4]) < 1e-9);
        QVERIFY(std::abs(curves.back().plan.at(3.0).v[4]) > 1.0); // smooth passes through moving
    }

    void exportsWriteFilesThatParse()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        EngineeringScreen screen(defaultRobotModel());
        screen.resize(1200, 800);

        const QString csvPath = dir.filePath("curves.csv");
        QVERIFY(screen.exportCsv(csvPath).ok());
        QFile csv(csvPath);
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = csv.readAll().trimmed().split('\n');
        QCOMPARE(lines.size(), 1 + 4 * ComparisonPlanner::kChartSamples);
        QCOMPARE(lines[0].split(',').size(), 3 + 4 * kJointCount);
        QVERIFY(lines[0].startsWith("curve,phase,t_s,q1_deg"));
        const QList<QByteArray> last = lines.back().split(',');
        QCOMPARE(last[0], QByteArray("nonic"));
        QCOMPARE(last[2].toDouble(), 6.0);
        QCOMPARE(last[3 + 4].toDouble(), 0.5); // q5 at T

        const QString jsonPath = dir.filePath("curves.json");
        QVERIFY(screen.exportJson(jsonPath).ok());
        QFile json(jsonPath);
        QVERIFY(json.open(QIODevice::ReadOnly));
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(json.readAll(), &error);
        QCOMPARE(error.error, QJsonParseError::NoError);
        QCOMPARE(doc.object()["schema"].toString(), QString("spoonbot.samples/1"));
        const QJsonArray curves = doc.object()["curves"].toArray();
        QCOMPARE(curves.size(), 4);
        const QJsonObject septic = curves[2].toObject();
        QCOMPARE(septic["label"].toString(), QString("septic"));
        const double peak = septic["metrics"]["joints"][4]["peak_velocity_deg_s"].toDouble();
        QVERIFY(std::abs(peak - 37.0) < 0.05);
        QCOMPARE(septic["samples"].toArray().size(), ComparisonPlanner::kChartSamples);
        // The parabolic's acceleration steps at its end: unbounded, so null.
        QVERIFY(curves[0]["metrics"]["joints"][4]["peak_acceleration_deg_s2"].isNull());

    }

    void chartPicturesAreTwiceTheScreenWithoutTheReadout()
    {
        QTemporaryDir dir;
        EngineeringScreen screen(defaultRobotModel());
        screen.resize(1200, 800);
        screen.show();
        QVERIFY(QTest::qWaitForWindowExposed(&screen));
        const QSize onScreen = screen.charts().size();
        QVERIFY(onScreen.width() > 300 && onScreen.height() > 200);

        const QString pngPath = dir.filePath("charts.png");
        QVERIFY(screen.exportCharts(pngPath).ok());
        const QImage png(pngPath);
        QCOMPARE(png.size(), onScreen * EngineeringScreen::kChartPictureScale);

        const QString svgPath = dir.filePath("charts.svg");
        QVERIFY(screen.exportCharts(svgPath).ok());
        QSvgRenderer svg(svgPath);
        QVERIFY(svg.isValid());
        QCOMPARE(svg.viewBox().size(), onScreen);
        QFile file(svgPath);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString text = QString::fromUtf8(file.readAll());
        QVERIFY(text.contains("time t [s]"));
        QVERIFY(text.contains(QString::fromUtf8("v [°/s]")));
        QVERIFY2(!text.contains(screen.charts().hoverText()), "the hover read-out is in the picture");

        QVERIFY(!screen.exportCharts(dir.filePath("charts.bmp")).ok()); // PNG or SVG only
    }

    void exportNameProposal_data()
    {
        QTest::addColumn<QStringList>("labels");
        QTest::addColumn<QString>("suffix");
        QTest::addColumn<QString>("name");
        QTest::newRow("one profile") << QStringList{"septic"} << "csv" << "septic-2026-12-18.csv";
        QTest::newRow("Table VII") << QStringList{"parabolic", "cubic", "septic", "nonic"} << "png"
                                   << "parabolic+cubic+septic+nonic-2026-12-18.png";
        QTest::newRow("via path") << QStringList{"poly:11 (stop)", "smooth (min-jerk)"} << "json"
                                  << "poly-11-stop+smooth-min-jerk-2026-12-18.json";
        QTest::newRow("nothing planned") << QStringList{} << "svg" << "curves-2026-12-18.svg";
    }
    void exportNameProposal()
    {
        QFETCH(QStringList, labels);
        QFETCH(QString, suffix);
        QFETCH(QString, name);
        std::vector<ComparisonCurve> curves(std::size_t(labels.size()));
        for (int i = 0; i < labels.size(); ++i)
            curves[std::size_t(i)].label = labels[i];
        QCOMPARE(proposedExportName(curves, suffix, QDate(2026, 12, 18)), name);
    }

    void exportSuffix_data()
    {
        QTest::addColumn<QString>("typed");
        QTest::addColumn<QString>("written");
        QTest::newRow("none") << "/tmp/run" << "/tmp/run.csv";
        QTest::newRow("already") << "/tmp/run.csv" << "/tmp/run.csv";
        QTest::newRow("upper case") << "/tmp/run.CSV" << "/tmp/run.CSV";
        QTest::newRow("another") << "/tmp/run.txt" << "/tmp/run.txt.csv";
    }
    void exportSuffix()
    {
        QFETCH(QString, typed);
        QFETCH(QString, written);
        QCOMPARE(withSuffix(typed, "csv"), written);
    }

    void exportDialogProposesANameAndAddsTheSuffix()
    {
        QTemporaryDir dir;
        EngineeringScreen screen(defaultRobotModel());
        QString proposed;
        QTimer::singleShot(0, &screen, [&] {
            auto *dialog = qobject_cast<QFileDialog *>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            proposed = dialog->selectedFiles().value(0);
            dialog->selectFile(dir.filePath("mine")); // typed without a suffix
            QMetaObject::invokeMethod(dialog, "accept"); // as pressing Save
        });
        childNamed<QPushButton>(screen, QString::fromUtf8("Export CSV…"))->click();
        QCOMPARE(QFileInfo(proposed).fileName(),
                 "parabolic+cubic+septic+nonic-" + QDate::currentDate().toString(Qt::ISODate) + ".csv");
        QVERIFY(QFile::exists(dir.filePath("mine.csv")));
        QVERIFY2(screen.statusText().contains("mine.csv"), qPrintable(screen.statusText()));
    }

    void exportToAMissingDirectoryNamesThePath()
    {
        EngineeringScreen screen(defaultRobotModel());
        const VoidResult status = screen.exportCsv("/nonexistent-dir/curves.csv");
        QVERIFY(!status.ok());
        QCOMPARE(status.error().code, ErrorCode::Io);
        QVERIFY(QString::fromStdString(status.error().message).contains("/nonexistent-dir/curves.csv"));
    }

    void runThenMeasuredIsComparedWithThePlan()
    {
        EngineeringScreen screen(defaultRobotModel());
        QSignalSpy execute(&screen, &EngineeringScreen::executeRequested);
        auto *run = childNamed<QPushButton>(screen, "Run the chosen curve on the robot");
        QVERIFY(run && run->isEnabled());
        run->click();
        QCOMPARE(execute.count(), 1);
        const auto plan = execute.at(0).at(0).value<ExecutablePlan>();
        QCOMPARE(plan.durationS, 6.0);
        QVERIFY(std::abs(plan.at(6.0).q[4] - 0.5) < 1e-9);

        // Setpoints lag the plan by 0.75 deg on joint 5; measured angles lag by 1.5 deg.
        QVector<MeasuredSample> samples;
        for (int k = 0; k <= 300; ++k) {
            MeasuredSample s;
            s.tS = k * 0.02;
            s.setpointDeg = plan.at(s.tS).q;
            s.setpointDeg[4] -= 0.75;
            s.actualDeg = plan.at(s.tS).q;
            (*s.actualDeg)[4] -= 1.5;
            s.accelMS2 = {0.0, 0.0, 9.81 + (k == 150 ? 0.5 : 0.0)};
            samples.append(s);
        }
        screen.setMeasured(samples);
        const QString summary = screen.measuredView().summaryText();
        QVERIFY2(summary.contains("301 samples over 6.00 s"), qPrintable(summary));
        QVERIFY2(summary.contains("setpoint deviation from the plan: 0.75° (J5)"), qPrintable(summary));
        QVERIFY2(summary.contains("measured deviation: 1.50° (J5)"), qPrintable(summary));
        QVERIFY2(summary.contains("1 g is 0.50 m/s²"), qPrintable(summary));
    }
};

SPOONBOT_TEST_MAIN_GUI(TestEngineering)
#include "tst_engineering.moc"
