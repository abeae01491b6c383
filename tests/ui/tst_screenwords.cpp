// What the screens say, on the real main window and the stepped simulated robot: refusals in
// plain words with the exact reason behind Details, messages that clear on the next action,
// a connection that says why it failed, a state line a screen reader can read, and the
// engineering screen's refused run that offers Move to start.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "engineering/engineeringscreen.h"
#include "engineering/measuredview.h"
#include "feedhelpers.h"
#include "guibench.h"
#include "messageline.h"
#include "settings/settingsscreen.h"
#include "stopbar.h"
#include "teach/jogpanel.h"
#include "teach/teachscreen.h"

#include <QAccessible>
#include <QChartView>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QToolButton>

#include <algorithm>
#include <set>

using namespace spoonbot;
using spoonbot::test::findNamed;

namespace {

//! Emulated time one gentle teach move needs at most [ms].
constexpr int kMoveBudgetMs = 30000;

//! What a screen reader reads as the widget's name.
QString spokenName(QWidget *widget)
{
    QAccessibleInterface *face = QAccessible::queryAccessibleInterface(widget);
    return face ? face->text(QAccessible::Name) : QString();
}

//! Clicks the teach screen's task-space jog button `direction` ("Up", "Away", ...).
void clickJog(test::GuiBench &bench, const QString &direction)
{
    auto *button = findNamed<QPushButton>(bench.window->teach(), QStringLiteral("Spoon %1").arg(direction));
    QVERIFY(button);
    QTest::mouseClick(button, Qt::LeftButton);
}

bool settled(test::GuiBench &bench)
{
    return bench.runUntil([&] { return bench.context.session().state() == session::SessionState::Ready; },
                          kMoveBudgetMs);
}

} // namespace

class TestScreenWords : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void refusedJogSpeaksInWordsAndClearsOnTheNextGoodJog()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        TeachScreen *teach = bench.window->teach();
        bench.window->showScreen(teach);

        clickJog(bench, QStringLiteral("Away")); // the arm is at full stretch at home
        const QString said = teach->messageLabel()->text();
        QCOMPARE(said, QStringLiteral("The arm can't reach further that way. Try Up or Down first."));
        QVERIFY(teach->messageLine()->detailsButton()->isVisible());
        QVERIFY(!teach->messageLine()->detailsLabel()->isVisible());
        QTest::mouseClick(teach->messageLine()->detailsButton(), Qt::LeftButton);
        QVERIFY(teach->messageLine()->detailsLabel()->isVisible());
        QVERIFY2(teach->messageLine()->detailsLabel()->text().contains(QStringLiteral("beyond reach")),
                 qPrintable(teach->messageLine()->detailsLabel()->text()));

        clickJog(bench, QStringLiteral("Up"));
        QCOMPARE(teach->messageLabel()->text(), QString());
        QVERIFY(!teach->messageLine()->detailsButton()->isVisible());
        QVERIFY(settled(bench));
    }

    void untaughtPoseMessageClearsOnTheNextAction()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.context.profiles().create(QStringLiteral("Ben")).ok());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        TeachScreen *teach = bench.window->teach();
        bench.window->showScreen(teach);
        QTest::mouseClick(findNamed<QPushButton>(teach, QStringLiteral("Move to Bowl 2")), Qt::LeftButton);
        QCOMPARE(teach->messageLabel()->text(), QStringLiteral("Bowl 2 is not taught yet."));
        clickJog(bench, QStringLiteral("Up"));
        QCOMPARE(teach->messageLabel()->text(), QString());
    }

    void stateLineNamesOnlyRealPhases()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        bench.window->showScreen(bench.window->teach());
        clickJog(bench, QStringLiteral("Up")); // a teach move has no caregiver phase
        QCOMPARE(bench.context.session().state(), session::SessionState::Moving);
        QCOMPARE(bench.window->stopBar()->stateText(), QStringLiteral("Moving"));
        QVERIFY(settled(bench));
        QCOMPARE(bench.window->stopBar()->stateText(), QStringLiteral("Ready"));
    }

    void settingsSaysWhenTheRobotIsConnected()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        SettingsScreen *settings = bench.window->settings();
        bench.window->showScreen(settings);
        settings->portCombo()->setEditText(QStringLiteral("sim"));
        QTest::mouseClick(findNamed<QPushButton>(settings, QStringLiteral("Connect to the chosen robot")), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return bench.context.link().state() == link::LinkState::Ready; }, 6000));
        const QString said = settings->messageLabel()->text();
        QVERIFY2(said.startsWith(QStringLiteral("Connected to Simulated robot, firmware ")), qPrintable(said));
    }

    void failedConnectSaysWhy_data()
    {
        QTest::addColumn<QString>("port");
        QTest::addColumn<QString>("why");
        QTest::newRow("unplugged") << QStringLiteral("/dev/spoonbot-test-unplugged")
                                   << QStringLiteral("No robot is plugged in at /dev/spoonbot-test-unplugged. "
                                                     "Check the cable, then press Connect.");
    }

    void failedConnectSaysWhy()
    {
        QFETCH(QString, port);
        QFETCH(QString, why);
        session::AppContext context; // the real serial transport
        MainWindow window(context);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.showScreen(window.settings());
        window.settings()->portCombo()->setEditText(port);
        QTest::mouseClick(findNamed<QPushButton>(window.settings(), QStringLiteral("Connect to the chosen robot")),
                          Qt::LeftButton);
        QTRY_COMPARE(window.stopBar()->connectionText(), QStringLiteral("Not connected. %1").arg(why));
        QCOMPARE(window.settings()->messageLabel()->text(), why);
        QVERIFY(window.settings()->messageLine()->detailsLabel()->text().contains(port));
    }

    void screenReaderHearsTheLiveText()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        StopBar *bar = bench.window->stopBar();
        CaregiverScreen *feed = bench.window->caregiver();
        QTest::mouseClick(bar->stopButton(), Qt::LeftButton);
        QCOMPARE(bench.context.session().state(), session::SessionState::Stopped);
        const QString spoken = spokenName(bar->stateLabel());
        QVERIFY2(spoken.startsWith(QStringLiteral("STOPPED")), qPrintable(spoken));
        QCOMPARE(spokenName(feed->reasonLabel()), QStringLiteral("Stopped. Press Clear stop when it is safe."));
        // Offscreen has no accessibility bridge to listen to; the names above are what
        // AT-SPI reads (checked under Xvfb), and Qt announces a label's new text as its new
        // name only while no fixed name hides it.
        QCOMPARE(spokenName(bench.window->teach()->messageLabel()), bench.window->teach()->messageLabel()->text());

        // Fields that had no name at all.
        QCOMPARE(spokenName(bench.window->settings()->portCombo()->lineEdit()), QStringLiteral("Robot port"));
        auto *curve = findNamed<QComboBox>(bench.window->engineering(), QStringLiteral("Curve to run on the robot"));
        bool labelled = false;
        for (QLabel *label : bench.window->engineering()->findChildren<QLabel *>())
            labelled = labelled || (label->buddy() == curve && !label->isHidden() && !label->text().isEmpty());
        QVERIFY(labelled);
    }

    void refusedRunOffersMoveToStartAndThenRuns()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        bench.window->showScreen(bench.window->teach());
        clickJog(bench, QStringLiteral("Up")); // the servos hold a pose away from the curve's start
        QVERIFY(settled(bench));

        EngineeringScreen *engineering = bench.window->engineering();
        bench.window->showScreen(engineering);
        auto *run = findNamed<QPushButton>(engineering, QStringLiteral("Run the chosen curve on the robot"));
        auto *moveToStart = findNamed<QPushButton>(engineering, QStringLiteral("Move the arm gently to where the chosen curve starts"));
        QVERIFY(run && moveToStart);
        QVERIFY(!moveToStart->isVisible());
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY(!bench.context.recorder().recording());
        QVERIFY(moveToStart->isVisible());
        const QString why = engineering->statusText();
        QVERIFY2(why.contains(QStringLiteral("the arm is not where it starts")), qPrintable(why));

        QTest::mouseClick(moveToStart, Qt::LeftButton);
        QCOMPARE(bench.context.session().state(), session::SessionState::Moving);
        QVERIFY(settled(bench));
        QVERIFY(!moveToStart->isVisible());
        QVERIFY2(engineering->statusText().startsWith(QStringLiteral("The arm is at the start")),
                 qPrintable(engineering->statusText()));
        // The paper's parabola ends at 33.8 deg/s: the arm cannot stop from that within its limits.
        auto *curve = findNamed<QComboBox>(engineering, QStringLiteral("Curve to run on the robot"));
        QCOMPARE(curve->currentText(), QStringLiteral("parabolic"));
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY(!bench.context.recorder().recording());
        QVERIFY2(engineering->statusText().contains(QStringLiteral("a plan must end at rest")),
                 qPrintable(engineering->statusText()));
        curve->setCurrentText(QStringLiteral("septic"));
        QTest::mouseClick(run, Qt::LeftButton);
        QVERIFY2(bench.context.recorder().recording(), qPrintable(engineering->statusText()));
        const QString before = engineering->measuredView().summaryText();
        QVERIFY(bench.runUntil([&] { return engineering->measuredView().summaryText() != before; }, 10000));
        for (QLabel *label : engineering->measuredView().findChildren<QLabel *>()) {
            if (label->text() == engineering->measuredView().summaryText())
                QCOMPARE(spokenName(label), label->text()); // a screen reader reads the new summary
        }

        // Planned, setpoint and measured curves differ by colour and by dash.
        std::set<QRgb> colours;
        std::set<int> styles;
        const QList<QAbstractSeries *> series = engineering->measuredView().view()->chart()->series();
        for (QAbstractSeries *s : series) {
            const QPen pen = static_cast<QLineSeries *>(s)->pen();
            colours.insert(pen.color().rgb());
            styles.insert(static_cast<int>(pen.style()));
        }
        QCOMPARE(static_cast<std::size_t>(series.size()), colours.size());
        QCOMPARE(static_cast<std::size_t>(series.size()), styles.size());
        QVERIFY(series.size() >= 2);
    }

    void longStatusDoesNotWidenTheEngineeringScreen()
    {
        QTemporaryDir dir;
        test::GuiBench bench(dir.path());
        QVERIFY(bench.showWindow());
        EngineeringScreen *engineering = bench.window->engineering();
        bench.window->showScreen(engineering);
        const int widthPx = engineering->minimumSizeHint().width();
        // A long status: a refused run with the link's exact reason.
        engineering->showRunResult(Error{ErrorCode::Infeasible,
                                         "the robot link is disconnected; a plan needs it ready (connected, idle, "
                                         "no stop or fault latched), and this sentence is longer than any screen",
                                         -1});
        QVERIFY(engineering->statusText().contains(QStringLiteral("longer than any screen")));
        QCoreApplication::processEvents();
        QCOMPARE(engineering->minimumSizeHint().width(), widthPx);
        auto *page = qobject_cast<QScrollArea *>(bench.window->tabs()->currentWidget());
        QVERIFY(page);
        QVERIFY(!page->horizontalScrollBar()->isVisible());
    }
};

SPOONBOT_TEST_MAIN_GUI(TestScreenWords)
#include "tst_screenwords.moc"
