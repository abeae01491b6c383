// The STOP button on the simulated robot as the link sees it: STATUS reports it, the link
// goes STOPPED, and a board whose button is pressed when the host connects keeps the
// handshake waiting (no error, no configuration refused) until the button is released.

#include "common/testmain.h"
#include "simbench.h"

#include <QSignalSpy>

using namespace spoonbot;
using link::LinkState;

class TestLinkStopButton : public QObject
{
    Q_OBJECT

private slots:
    void telemetryReportsTheButton()
    {
        test::SimBench bench;
        QVERIFY(bench.connect());
        QSignalSpy stopped(&bench.link, &link::RobotLink::stopped);
        bench.robot->setStopButtonPressed(true);
        QVERIFY(bench.runUntil([&] { return bench.link.lastTelemetry().stopButton; }, 300));
        QCOMPARE(bench.link.state(), LinkState::Stopped);
        QCOMPARE(stopped.count(), 1);
        QVERIFY(bench.link.lastTelemetry().stopLatched);
        bench.robot->setStopButtonPressed(false);
        QVERIFY(bench.runUntil([&] { return !bench.link.lastTelemetry().stopButton; }, 300));
        QCOMPARE(bench.link.state(), LinkState::Stopped); // released, latched until CLEAR
        bench.link.clearFault();
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Ready; }, 500));
    }

    void pressedWhenConnectingHoldsTheHandshake()
    {
        test::SimBench bench;
        bench.robot->setStopButtonPressed(true);
        QSignalSpy errors(&bench.link, &link::RobotLink::errorOccurred);
        bench.link.connectTo(QStringLiteral("sim"), bench.model);
        bench.run(3000);
        QCOMPARE(bench.link.state(), LinkState::Connecting);
        QVERIFY(bench.link.lastTelemetry().stopButton);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Stopped);
        QVERIFY(!bench.robot->servosPowered());
        QCOMPARE(errors.count(), 0);
        bench.robot->setStopButtonPressed(false);
        QVERIFY(bench.runUntil([&] { return bench.link.state() == LinkState::Ready; }, 1000));
        QCOMPARE(errors.count(), 0);
        QCOMPARE(bench.robot->firmwareState(), proto::State::Idle);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestLinkStopButton)
#include "tst_linkstopbutton.moc"
