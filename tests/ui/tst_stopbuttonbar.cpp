// The STOP button on the robot, pressed on the simulated robot during a Feed, as the
// caregiver sees it on the real main window: the top bar says so, the arm holds, Clear stop
// is refused with the reason while it is pressed, and works once it is released.

#include "caregiver/caregiverscreen.h"
#include "common/testmain.h"
#include "feedhelpers.h"
#include "stopbar.h"

#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>

using namespace spoonbot;
using session::SessionState;

namespace {
const QString kPressedText = QStringLiteral("STOP button pressed on the robot — the arm holds still.");
const QString kRefusedText =
    QStringLiteral("The STOP button on the robot is pressed: release it, then press Clear stop.");
} // namespace

class TestStopButtonBar : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void pressedOnTheRobotDuringAFeed()
    {
        test::ExampleBench bench;
        QVERIFY(bench.installed);
        QVERIFY(bench.showWindow());
        StopBar *bar = bench.window->stopBar();
        session::FeedingSession &session = bench.context.session();
        QVERIFY(bench.connect());
        QTest::mouseClick(bench.window->caregiver()->feedButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Moving; }, 2000));
        bench.run(1000);

        bench.robot->setStopButtonPressed(true);
        QVERIFY(bench.runUntil([&] { return session.stopButtonPressed(); }, 500));
        QCOMPARE(session.state(), SessionState::Stopped);
        QCOMPARE(bar->stateText(), kPressedText);
        const JointVector heldDeg = bench.robot->commandedDeg();
        bench.run(1000);
        QCOMPARE(bench.robot->commandedDeg(), heldDeg);

        QSignalSpy refused(&session, &session::FeedingSession::clearRefused);
        QVERIFY(bar->clearButton()->isVisible());
        QTest::mouseClick(bar->clearButton(), Qt::LeftButton);
        QCOMPARE(refused.count(), 1);
        QCOMPARE(bar->stateText(), kRefusedText);
        bench.run(500);
        QCOMPARE(session.state(), SessionState::Stopped);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Stopped);

        bench.robot->setStopButtonPressed(false);
        QVERIFY(bench.runUntil([&] { return !session.stopButtonPressed(); }, 500));
        QCOMPARE(session.state(), SessionState::Stopped); // released, still latched
        QCOMPARE(bar->stateText(), QStringLiteral("STOPPED — the arm holds still. Press Clear stop when it is safe."));
        QTest::mouseClick(bar->clearButton(), Qt::LeftButton);
        QVERIFY(bench.runUntil([&] { return session.state() == SessionState::Ready; }, 2000));
        QCOMPARE(refused.count(), 1);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Idle);
    }
};

SPOONBOT_TEST_MAIN_GUI(TestStopButtonBar)
#include "tst_stopbuttonbar.moc"
