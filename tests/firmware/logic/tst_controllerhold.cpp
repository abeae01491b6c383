// Holds the board latches by itself (a STOP seen by the receive interrupt, the STOP
// button) and the controller following them: state, commanded angles that match what the
// servos really hold, STATUS flags, and CLEAR refused while the button is pressed.

#include "common/testmain.h"
#include "controllerfixture.h"
#include "logic/safety.h"

#include <QtTest/QTest>

using namespace spoonbot::test;
using proto::Code;
using proto::MsgType;
using proto::State;

namespace {

//! Configured and running a ramp of 100 cdeg per tick, two ticks played.
void startRamp(ControllerFixture &f)
{
    QVERIFY(f.configureAll(fastJoint()));
    QVERIFY(isAck(f.sendSetpoints(0, {uniform(100), uniform(200), uniform(300), uniform(400),
                                      uniform(500), uniform(600)})));
    QVERIFY(isAck(f.send(MsgType::Start)));
    f.tick(2);
    QCOMPARE(f.commanded(), uniform(200));
}

//! One tick whose widths the board drops: the hold latches between the tick and the
//! point where the board would have applied them.
void tickThenBoardHolds(ControllerFixture &f)
{
    f.platform.nowMs += proto::kServoPeriodMs;
    f.controller.servoTick();
    f.platform.held = true;
    f.platform.emitted = false;
    f.controller.poll();
}

} // namespace

class TestControllerHold : public QObject
{
    Q_OBJECT

private slots:
    void boardHoldStopsAtTheEmittedPose()
    {
        ControllerFixture f;
        startRamp(f);
        tickThenBoardHolds(f);
        QCOMPARE(f.controller.state(), State::Stopped);
        // The setpoint of 300 never reached a servo: STATUS says where they are.
        QCOMPARE(f.commanded(), uniform(200));
        QCOMPARE(f.controller.status().bufferFill, uint8_t(0));
        const uint16_t pulse = f.platform.pulses[0];
        f.tick(5);
        QCOMPARE(f.platform.pulses[0], pulse);
        // The STOP frame the interrupt saw arrives too: acknowledged, nothing changes.
        QVERIFY(isAck(f.send(MsgType::Stop)));
        QVERIFY(isAck(f.send(MsgType::Clear)));
        QVERIFY(!f.platform.held);
        // Moving on from the emitted pose keeps within the slew limit.
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(2000)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick();
        QCOMPARE(f.commanded(), uniform(int16_t(200 + fw::safety_maxStepCdeg(fastJoint()))));
    }

    void boardHoldAfterTheWidthsWereEmittedKeepsThem()
    {
        ControllerFixture f;
        startRamp(f);
        f.tick();
        f.platform.held = true; // emitted stays true: the widths of 300 are on the servos
        f.controller.poll();
        QCOMPARE(f.controller.state(), State::Stopped);
        QCOMPARE(f.commanded(), uniform(300));
    }

    void boardHoldOfTheFirstSetpointLeavesTheServosUnpowered()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(700)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        tickThenBoardHolds(f);
        QVERIFY(!f.controller.servosPowered());
        QCOMPARE(f.commanded(), uniform(0));
    }

    void stopButtonStopsInEveryState_data()
    {
        QTest::addColumn<int>("state");
        QTest::newRow("idle") << int(State::Idle);
        QTest::newRow("running") << int(State::Running);
        QTest::newRow("paused") << int(State::Paused);
    }

    void stopButtonStopsInEveryState()
    {
        QFETCH(int, state);
        ControllerFixture f;
        if (State(state) != State::Idle)
            startRamp(f);
        if (State(state) == State::Paused)
            QVERIFY(isAck(f.send(MsgType::Pause)));
        const auto before = f.commanded();
        f.platform.buttonPressed = true; // the board's interrupt holds at once
        f.platform.held = true;
        f.controller.poll();
        QCOMPARE(f.controller.state(), State::Stopped);
        QCOMPARE(f.commanded(), before);
        const proto::Status s = f.controller.status();
        QVERIFY(s.flags & proto::kFlagStopButton);
        QVERIFY(s.flags & proto::kFlagStopLatched);
        f.tick(10);
        QCOMPARE(f.commanded(), before);

        // Latched until released AND cleared.
        QVERIFY(isNak(f.send(MsgType::Clear), Code::StopButton));
        QVERIFY(isNak(f.send(MsgType::Start), Code::Stopped));
        QVERIFY(f.platform.held);
        f.platform.buttonPressed = false;
        f.tick();
        QCOMPARE(f.controller.state(), State::Stopped);
        QVERIFY(!(f.controller.status().flags & proto::kFlagStopButton));
        QVERIFY(isAck(f.send(MsgType::Clear)));
        QCOMPARE(f.controller.state(), State::Idle);
        QVERIFY(!f.platform.held);
    }

    void stopButtonPolledWithoutItsInterrupt()
    {
        // Should the interrupt ever miss the edge, the next poll still holds.
        ControllerFixture f;
        startRamp(f);
        f.platform.buttonPressed = true;
        f.controller.poll();
        QVERIFY(f.platform.held);
        QCOMPARE(f.controller.state(), State::Stopped);
    }

    void stopButtonPressedAtPowerOnKeepsTheArmHeld()
    {
        FakePlatform platform;
        platform.buttonPressed = true;
        platform.held = true; // latched by the board's init, before the controller runs
        fw::Controller controller(platform);
        controller.begin();
        controller.poll();
        QCOMPARE(controller.state(), State::Stopped);
        QVERIFY(controller.status().flags & proto::kFlagStopButton);
        QVERIFY(!controller.servosPowered());
    }

    void stopButtonDuringAFaultKeepsTheFault()
    {
        ControllerFixture f;
        startRamp(f);
        f.tick(20); // host silent
        QCOMPARE(f.controller.state(), State::Fault);
        QVERIFY(f.platform.held);
        f.platform.buttonPressed = true;
        f.controller.poll();
        QCOMPARE(f.controller.state(), State::Fault);
        QVERIFY(isNak(f.send(MsgType::Clear), Code::StopButton));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestControllerHold)
#include "tst_controllerhold.moc"
