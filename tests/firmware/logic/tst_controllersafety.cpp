// The controller's latches and replies: host silence, STOP, invalid, replayed and
// skipped frames, configuration checks, STATUS rate and one reply per host frame.

#include "common/testmain.h"
#include "controllerfixture.h"

#include <QtTest/QTest>

#include <cstdlib>
#include <random>

using namespace spoonbot::test;
using proto::Code;
using proto::MsgType;
using proto::State;

Q_DECLARE_METATYPE(proto::Code)


class TestControllerSafety : public QObject
{
    Q_OBJECT

private slots:
    void hostSilenceFaultsWithin300ms()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        for (uint16_t b = 0; b < 4; ++b) {
            std::vector<Pose> poses;
            for (int k = 0; k < 8; ++k)
                poses.push_back(uniform(int16_t(10 * (8 * b + k))));
            QVERIFY(isAck(f.sendSetpoints(uint16_t(8 * b), poses)));
        }
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick(14); // 280 ms of silence: still playing
        QCOMPARE(f.controller.state(), State::Running);
        QCOMPARE(f.commanded(), uniform(130));
        f.tick(); // 300 ms
        QCOMPARE(f.controller.state(), State::Fault);
        QCOMPARE(f.controller.fault(), Code::HostSilent);
        QCOMPARE(f.commanded(), uniform(130));
        const uint16_t held = f.platform.pulses[0];
        f.tick(20);
        QCOMPARE(f.commanded(), uniform(130));
        QCOMPARE(f.platform.pulses[0], held);
        // Latched: nothing moves it until CLEAR.
        QVERIFY(isNak(f.send(MsgType::Start), Code::Faulted));
        QVERIFY(isNak(f.sendSetpoints(32, {uniform(0)}), Code::Faulted));
        QVERIFY(isNak(f.send(MsgType::Resume), Code::Faulted));
        QCOMPARE(f.controller.status().fault, Code::HostSilent);
        QVERIFY(isAck(f.send(MsgType::Clear)));
        QCOMPARE(f.controller.state(), State::Idle);
        QCOMPARE(f.controller.fault(), Code::Ok);
        QCOMPARE(f.controller.status().bufferFill, uint8_t(0));
    }

    void heartbeatsKeepItRunning()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(50)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        for (int i = 0; i < 50; ++i) {
            f.tick(5);
            QVERIFY(isAck(f.send(MsgType::Heartbeat)));
        }
        QCOMPARE(f.controller.state(), State::Running);
        // Paused is not moving: silence there is no fault.
        QVERIFY(isAck(f.send(MsgType::Pause)));
        f.tick(100);
        QCOMPARE(f.controller.state(), State::Paused);
    }

    void stopLatchesWithinOneTick()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(100), uniform(200), uniform(300), uniform(400)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick(2);
        QVERIFY(isAck(f.send(MsgType::Stop)));
        f.tick();
        QCOMPARE(f.controller.state(), State::Stopped);
        QCOMPARE(f.commanded(), uniform(200));
        QVERIFY(f.controller.status().flags & proto::kFlagStopLatched);
        QVERIFY(isNak(f.sendSetpoints(4, {uniform(500)}), Code::Stopped));
        QVERIFY(isNak(f.send(MsgType::Start), Code::Stopped));
        QVERIFY(isNak(f.send(MsgType::Resume), Code::Stopped));
        proto::Config config;
        QVERIFY(isNak(f.sendMessage(config), Code::Stopped));
        f.tick(10);
        QCOMPARE(f.commanded(), uniform(200));
        QVERIFY(isAck(f.send(MsgType::Clear)));
        QCOMPARE(f.controller.state(), State::Idle);
        // After CLEAR any sequence number may start a new motion.
        QVERIFY(isAck(f.sendSetpoints(9000, {uniform(250)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick();
        QCOMPARE(f.commanded(), uniform(250));
    }

    void invalidFramesAreNakedAndNeverMove()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(100)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick(2);
        const size_t before = f.platform.replies.size();
        const auto garbage = f.feed({0x05, 0x42, 0x43, 0x44, 0x45, 0x00});
        QCOMPARE(int(garbage.size()), 1);
        QCOMPARE(garbage[0].type, kNak);
        QCOMPARE(nakOf(garbage[0]).error, Code::FrameCrc);
        QCOMPARE(nakOf(garbage[0]).rejectedType, uint8_t(0));
        QVERIFY(isNak(f.feed({0x03, 0x21, 0x21, 0x21, 0x00}), Code::FrameCobs));
        QVERIFY(isNak(f.send(MsgType::Status, std::vector<uint8_t>(45)), Code::UnknownType)); // F→H type
        QVERIFY(isNak(f.send(MsgType::Start, {1}), Code::BadLength));
        QCOMPARE(f.platform.replies.size(), before + 4);
        f.tick(3);
        QCOMPARE(f.commanded(), uniform(100));
        const proto::Status s = f.controller.status();
        QCOMPARE(s.rxCrcErrors, uint16_t(1));
        QCOMPARE(s.rxFramingErrors, uint16_t(1));
        QCOMPARE(s.rxMessageErrors, uint16_t(1)); // UNKNOWN_TYPE here is the controller's
    }

    void replayedAndSkippedBatchesAreRejected()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        QVERIFY(isAck(f.sendSetpoints(100, std::vector<Pose>(8, uniform(10)))));
        auto replay = f.sendSetpoints(100, std::vector<Pose>(8, uniform(99)));
        QVERIFY(isNak(replay, Code::SeqReplay));
        QCOMPARE(nakOf(replay[0]).nextSeq, uint16_t(108));
        QVERIFY(isNak(f.sendSetpoints(110, {uniform(0)}), Code::SeqGap));
        QCOMPARE(f.controller.status().bufferFill, uint8_t(8));
        QVERIFY(isAck(f.sendSetpoints(108, {uniform(20)})));
    }

    void bufferFullIsRejected()
    {
        ControllerFixture f;
        for (uint16_t b = 0; b < 8; ++b)
            QVERIFY(isAck(f.sendSetpoints(uint16_t(8 * b), std::vector<Pose>(8, uniform(0)))));
        auto full = f.sendSetpoints(64, {uniform(0)});
        QVERIFY(isNak(full, Code::BufferFull));
        QCOMPARE(nakOf(full[0]).freeSetpoints, uint8_t(0));
    }

    void configIsValidatedAndNamesTheJoint()
    {
        ControllerFixture f;
        proto::Config bad;
        bad.joint = 3;
        bad.config.direction = 0;
        auto replies = f.sendMessage(bad);
        QVERIFY(isNak(replies, Code::ConfigDirection));
        QCOMPARE(nakOf(replies[0]).joint, uint8_t(3));
        bad.joint = 5;
        bad.config.direction = 1;
        QVERIFY(isNak(f.sendMessage(bad), Code::ConfigJoint));
        QCOMPARE(f.controller.configuredMask(), uint8_t(0));
        QVERIFY(f.configureAll());
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(0)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        proto::Config good;
        QVERIFY(isNak(f.sendMessage(good), Code::Busy));
    }

    void statusAtFixedRateWhileConnected()
    {
        ControllerFixture f;
        f.tick(20);
        QCOMPARE(int(f.repliesOfType(MsgType::Status).size()), 0); // never heard the host
        QVERIFY(isAck(f.send(MsgType::Heartbeat)));
        f.tick(20); // 400 ms
        QCOMPARE(int(f.repliesOfType(MsgType::Status).size()), 4);
        f.tick(50); // silent for 1.4 s: STATUS stops after 1 s
        QCOMPARE(int(f.repliesOfType(MsgType::Status).size()), 9);
        const proto::Status s = lastStatus(f);
        QCOMPARE(s.accelMg[2], int16_t(1000));
        QVERIFY(s.flags & proto::kFlagImuOk);
        QCOMPARE(s.freeSetpoints, uint8_t(64));
    }

    void everyHostFrameGetsOneReplyProperty()
    {
        std::mt19937 rng(propertySeed());
        ControllerFixture f;
        const MsgType commands[] = {MsgType::HelloRequest, MsgType::Start, MsgType::Pause, MsgType::Resume,
                                    MsgType::Stop, MsgType::Clear, MsgType::Heartbeat};
        for (int c = 0; c < propertyCases(); ++c) {
            std::vector<Reply> replies;
            switch (rng() % 3) {
            case 0: replies = f.send(commands[rng() % 7]); break;
            case 1: replies = f.sendSetpoints(uint16_t(rng() % 16), {uniform(int16_t(rng()))}); break;
            default: {
                proto::Config config;
                config.joint = uint8_t(rng() % 6);
                replies = f.sendMessage(config);
            }
            }
            QCOMPARE(int(replies.size()), 1);
            f.tick(int(rng() % 3));
        }
    }
};

SPOONBOT_TEST_MAIN_CORE(TestControllerSafety)
#include "tst_controllersafety.moc"
