// Bite timing on the Feed screen: the At the mouth choice sets the profile's wait; during a
// timed wait the reason line counts down, +5 s (the primary action when Done may not end the
// wait) gives extra time without leaving the screen, and Done shows only when it may end it.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "feedhelpers.h"

#include <QComboBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>

using namespace spoonbot;
using session::SessionState;

class TestMouthWait : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void extraTimeLengthensTheWaitOnScreen()
    {
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        QVERIFY(bench.connect());
        CaregiverScreen *screen = bench.window->caregiver();
        session::FeedingSession &session = bench.context.session();
        auto *wait = test::findNamed<QComboBox>(screen, QStringLiteral("At the mouth"));
        QVERIFY(wait);
        const int twoS = wait->findText(QStringLiteral("Wait 2 seconds, then return"));
        QVERIFY(twoS >= 0);
        wait->setCurrentIndex(twoS);
        emit wait->activated(twoS);
        QCOMPARE(session.profile()->parameters.dwellS, 2.0);
        QVERIFY(!session.profile()->doneEndsWait);

        QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, test::kCycleBudgetMs));
        const std::uint32_t arrivedMs = bench.robot->nowMs();
        QVERIFY(!screen->doneButton()->isVisible()); // this wait is not ended by Done
        QVERIFY(screen->extraTimeButton()->isVisible());
        QCOMPARE(screen->primaryAction(), screen->extraTimeButton());
        QCOMPARE(screen->reasonLabel()->text(), QStringLiteral("The spoon is at the mouth; it goes back in 2 s."));
        bench.run(1000);
        QTest::mouseClick(screen->extraTimeButton(), Qt::LeftButton);
        QCOMPARE(screen->reasonLabel()->text(), QStringLiteral("The spoon is at the mouth; it goes back in 6 s."));
        bench.run(3000); // past the first 2 s: still there
        QCOMPARE(session.state(), SessionState::WaitingForDone);
        QVERIFY(bench.runUntil([&] { return session.state() != SessionState::WaitingForDone; }, 10000));
        const double atMouthS = (bench.robot->nowMs() - arrivedMs) / 1000.0;
        QVERIFY2(std::abs(atMouthS - 7.0) < 0.15, qPrintable(QString::number(atMouthS)));
        QVERIFY(!screen->extraTimeButton()->isVisible());
        QSignalSpy finished(&session, &session::FeedingSession::cycleFinished);
        QVERIFY(bench.runUntil([&] { return finished.count() == 1; }, test::kCycleBudgetMs));

        // "or until I press Done": Done is offered beside +5 s and ends the wait.
        const int unlessDone = wait->findText(QStringLiteral("Wait 4 seconds, or until I press Done"));
        QVERIFY(unlessDone >= 0);
        wait->setCurrentIndex(unlessDone);
        emit wait->activated(unlessDone);
        QVERIFY(session.profile()->doneEndsWait);
        QTest::mouseClick(screen->feedButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::WaitingForDone; }, test::kCycleBudgetMs));
        QVERIFY(screen->doneButton()->isVisible() && screen->extraTimeButton()->isVisible());
        QCOMPARE(screen->primaryAction(), screen->doneButton());
        QCOMPARE(screen->reasonLabel()->text(),
                 QStringLiteral("The spoon is at the mouth; it goes back in 4 s. Done sends it back now."));
        QTest::mouseClick(screen->doneButton(), Qt::LeftButton);
        QCOMPARE(session.state(), SessionState::Moving);
    }
};

SPOONBOT_TEST_MAIN_GUI(TestMouthWait)
#include "tst_mouthwait.moc"
