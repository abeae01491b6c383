// spoonbot-cli --plot: the engineering screen's charts drawn offscreen into PNG and SVG
// files of the asked size, with titled axes and units, without a display.

#include "clirun.h"
#include "common/testmain.h"

#include <QFile>
#include <QImage>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest/QTest>

namespace {

using spoonbot::test::runCli;
using Run = spoonbot::test::CliRun;

const QStringList kTableVII = {"--from", "90,90,0,0,-101", "--to", "90,90,0,0,0.5", "--duration", "6"};

//! Distinct colours in a coarse grid over the image: a blank picture has one.
int colourCount(const QImage &image)
{
    QSet<QRgb> colours;
    for (int y = 0; y < image.height(); y += 7)
        for (int x = 0; x < image.width(); x += 7)
            colours.insert(image.pixel(x, y));
    return int(colours.size());
}

} // namespace

class TestCliPlot : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    void pngHasTheAskedSize_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QSize>("size");
        QTest::newRow("plan, default 1600x1000") << (QStringList{"plan", "--profile", "septic"} + kTableVII) << QSize(1600, 1000);
        QTest::newRow("compare 800x500 at 1x") << (QStringList{"compare", "--plot-size", "800x500", "--plot-scale", "1"} + kTableVII)
                                               << QSize(800, 500);
        QTest::newRow("via 1200x900") << QStringList{"via", "--waypoints", "0,90,0,0,-90;20,80,-10,0,-80", "--plot-size", "1200x900"}
                                      << QSize(1200, 900);
        QTest::newRow("cycle") << QStringList{"cycle", "--poses", SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json"}
                               << QSize(1600, 1000);
    }
    void pngHasTheAskedSize()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QSize, size);
        const QString path = m_dir.filePath(QStringLiteral("%1.png").arg(QTest::currentDataTag()));
        const Run run = runCli(arguments + QStringList{"--plot", path});
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QVERIFY(!run.out.isEmpty()); // the data is printed as well
        const QImage image(path);
        QCOMPARE(image.size(), size);
        QVERIFY2(colourCount(image) > 20, qPrintable(QString::number(colourCount(image))));
    }

    void svgAxesAreTitledWithUnits()
    {
        const QString path = m_dir.filePath("compare.svg");
        const Run run = runCli(QStringList{"compare", "--plot", path} + kTableVII);
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString svg = QString::fromUtf8(file.readAll());
        for (const char *title : {"time t [s]", "q [°]", "v [°/s]", "a [°/s²]", "j [°/s³]", "septic J5"})
            QVERIFY2(svg.contains(QString::fromUtf8(title)), title);
        QVERIFY(!svg.contains("Point at a curve")); // no hover read-out in a picture
        QVERIFY(!svg.contains("septic J1"));        // joints that do not move are not drawn
    }

    void plotsWithoutADisplay()
    {
        QProcess process;
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        for (const char *name : {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM"})
            environment.remove(QString::fromLatin1(name));
        process.setProcessEnvironment(environment);
        const QString path = m_dir.filePath("headless.png");
        process.start(QStringLiteral(SPOONBOT_CLI_PATH), QStringList{"plan", "--plot", path} + kTableVII);
        QVERIFY(process.waitForFinished(60000));
        QCOMPARE(process.exitCode(), 0);
        QCOMPARE(QImage(path).size(), QSize(1600, 1000));
    }

    void badPlotOptionsAreRefused_data()
    {
        QTest::addColumn<QStringList>("options");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<QString>("message");
        QTest::newRow("suffix") << QStringList{"--plot", "/tmp/x.bmp"} << 2 << ".png or .svg, not '.bmp'";
        QTest::newRow("size") << QStringList{"--plot", "/tmp/x.png", "--plot-size", "10x500"} << 2
                              << "--plot-size width is 10 px; must be 16…16384 px";
        QTest::newRow("size form") << QStringList{"--plot", "/tmp/x.png", "--plot-size", "big"} << 2 << "WIDTHxHEIGHT";
        QTest::newRow("scale") << QStringList{"--plot", "/tmp/x.png", "--plot-scale", "0"} << 2 << "--plot-scale is 0";
        QTest::newRow("unwritable") << QStringList{"--plot", "/nonexistent-dir/x.png"} << 1 << "/nonexistent-dir/x.png";
    }
    void badPlotOptionsAreRefused()
    {
        QFETCH(QStringList, options);
        QFETCH(int, exitCode);
        QFETCH(QString, message);
        const Run run = runCli(QStringList{"plan"} + kTableVII + options);
        QCOMPARE(run.exitCode, exitCode);
        QVERIFY2(run.err.contains(message), qPrintable(run.err));
    }

private:
    QTemporaryDir m_dir;
};

SPOONBOT_TEST_MAIN_CORE(TestCliPlot)
#include "tst_cli_plot.moc"
