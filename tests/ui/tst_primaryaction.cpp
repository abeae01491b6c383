// The Feed screen's primary action on the real main window: Space and Enter press the visible
// one (Feed, Done, Continue) whatever widget has the focus, and the focus moves to it at every
// change — after Pause and Continue at the mouth, while paused with the focus on the Speed
// box, after switching tabs. The switches follow the same rule and skip untaught bowls.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "feedhelpers.h"
#include "teach/teachscreen.h"

#include <QAbstractSpinBox>
#include <QComboBox>
#include <QPushButton>
#include <QStandardPaths>
#include <QTabBar>
#include <QTabWidget>

using namespace spoonbot;
using session::CaregiverPhase;
using session::SessionState;

namespace {

//! A key typed by a person: it goes to the widget with the focus (else to the window).
void typeKey(QWidget *window, Qt::Key key)
{
    QWidget *focus = QApplication::focusWidget();
    QTest::keyClick(focus ? focus : window, key);
}

void clickTab(QTabWidget *tabs, int index)
{
    QTest::mouseClick(tabs->tabBar(), Qt::LeftButton, Qt::NoModifier, tabs->tabBar()->tabRect(index).center());
    QCOMPARE(tabs->currentIndex(), index);
}

} // namespace

class TestPrimaryAction : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void spaceOrEnterPressesThePrimaryAction_data()
    {
        QTest::addColumn<QString>("when");
        QTest::addColumn<int>("key");
        for (const auto &[name, key] : {std::pair{"Space", Qt::Key_Space}, std::pair{"Enter", Qt::Key_Return}}) {
            QTest::addRow("at the mouth after Pause and Continue, %s", name) << QStringLiteral("mouth") << int(key);
            QTest::addRow("paused, the Speed box focused, %s", name) << QStringLiteral("paused") << int(key);
            QTest::addRow("back from the Teach tab, %s", name) << QStringLiteral("tabs") << int(key);
        }
    }

    void spaceOrEnterPressesThePrimaryAction()
    {
        QFETCH(QString, when);
        QFETCH(int, key);
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        MainWindow *window = bench.window.get();
        CaregiverScreen *screen = window->caregiver();
        session::FeedingSession &session = bench.context.session();
        session::UserProfile profile = *session.profile();
        profile.parameters.dwellS = 0.0; // wait at the mouth for Done
        session.setProfile(profile);
        QVERIFY(bench.connect());
        QCOMPARE(QApplication::focusWidget(), screen->feedButton());

        if (when == QStringLiteral("tabs")) {
            clickTab(window->tabs(), 1);
            QAbstractSpinBox *field = window->teach()->findChildren<QAbstractSpinBox *>().value(0);
            QVERIFY(field);
            QTest::mouseClick(field, Qt::LeftButton);
            QCOMPARE(QApplication::focusWidget(), field);
            clickTab(window->tabs(), 0);
            QCOMPARE(QApplication::focusWidget(), screen->feedButton());
        } else {
            QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
            QVERIFY(bench.runUntil([&] { return bench.context.link().state() == link::LinkState::Running; }, 2000));
            QTest::mouseClick(screen->pauseButton(), Qt::LeftButton);
            QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Paused; }, 1000));
            QCOMPARE(QApplication::focusWidget(), screen->pauseButton()); // it reads Continue
            if (when == QStringLiteral("paused")) {
                test::findNamed<QComboBox>(screen, QStringLiteral("Speed"))->setFocus();
            } else {
                QTest::mouseClick(screen->pauseButton(), Qt::LeftButton);
                QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Moving; }, 1000));
                QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; },
                                       test::kCycleBudgetMs));
                QCOMPARE(QApplication::focusWidget(), screen->doneButton());
                // The caregiver looked at the options meanwhile.
                test::findNamed<QComboBox>(screen, QStringLiteral("Speed"))->setFocus();
            }
        }
        typeKey(window, static_cast<Qt::Key>(key));
        QVERIFY(!QApplication::activePopupWidget()); // no list opened instead
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Moving; }, 1000));
        if (when == QStringLiteral("mouth"))
            QCOMPARE(session.phase(), CaregiverPhase::Returning);
    }

    void switchesSkipUntaughtBowls_data()
    {
        QTest::addColumn<int>("mode");
        QTest::newRow("two switches: Space = next") << int(SwitchMode::TwoSwitch);
        QTest::newRow("one switch: the scan") << int(SwitchMode::OneSwitchScan);
    }

    void switchesSkipUntaughtBowls()
    {
        QFETCH(int, mode);
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        CaregiverScreen *screen = bench.window->caregiver();
        session::FeedingSession &session = bench.context.session();
        session::UserProfile profile = *session.profile();
        profile.bowls[2] = profile.bowls[0]; // bowls 1 and 3 taught, 2 and 4 not
        session.setProfile(profile);
        QVERIFY(bench.connect());
        screen->switchInput().setMode(static_cast<SwitchMode>(mode));
        QVERIFY(screen->bowlButton(0)->isChecked());

        const auto next = [&] {
            if (mode == int(SwitchMode::TwoSwitch))
                typeKey(bench.window.get(), Qt::Key_Space);
            else
                QTest::qWait(kScanIntervalMs + kScanIntervalMs / 4);
        };
        next();
        QVERIFY(screen->bowlButton(2)->isChecked());
        next();
        QVERIFY(screen->bowlButton(0)->isChecked());
        next();
        QVERIFY(screen->bowlButton(2)->isChecked());
        // The feeding switch feeds the chosen bowl, whatever has the focus.
        test::findNamed<QComboBox>(screen, QStringLiteral("Speed"))->setFocus();
        typeKey(bench.window.get(), mode == int(SwitchMode::TwoSwitch) ? Qt::Key_Return : Qt::Key_Space);
        QCOMPARE(session.state(), SessionState::Moving);
        QVERIFY(!QApplication::activePopupWidget());
        QVERIFY(screen->bowlButton(2)->isChecked());
    }
};

SPOONBOT_TEST_MAIN_GUI(TestPrimaryAction)
#include "tst_primaryaction.moc"
