// The portable controller on a fake board: power-up, configuration, playing, the safety
// rules (limits, velocity, underrun, host silence, STOP) and one reply per host frame.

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


class TestController : public QObject
{
    Q_OBJECT

private slots:
    void helloOnBegin()
    {
        ControllerFixture f;
        QCOMPARE(f.platform.wire.front(), uint8_t(0)); // resynchronising delimiter
        QCOMPARE(int(f.platform.replies.size()), 1);
        const Reply &r = f.platform.replies[0];
        QCOMPARE(r.type, uint8_t(MsgType::Hello));
        proto::Hello hello;
        QVERIFY(hello.unpack(r.body.data(), uint8_t(r.body.size())));
        QCOMPARE(hello.protocolVersion, uint8_t(2));
        QCOMPARE(hello.jointCount, uint8_t(5));
        QCOMPARE(hello.bufferSetpoints, uint16_t(64));
        QCOMPARE(hello.bufferBytes, uint16_t(255));
        QCOMPARE(hello.servoPeriodMs, uint8_t(20));
        QCOMPARE(hello.hostTimeoutMs, uint16_t(300));
        QCOMPARE(hello.configuredMask, uint8_t(0)); // blank EEPROM
        for (uint16_t p : f.platform.pulses)
            QCOMPARE(p, uint16_t(0));
        // HELLO_REQUEST is answered by HELLO with the request's seq.
        const auto again = f.send(MsgType::HelloRequest);
        QCOMPARE(int(again.size()), 1);
        QCOMPARE(again[0].type, uint8_t(MsgType::Hello));
        QCOMPARE(again[0].seq, uint8_t(1));
    }

    void noMotionBeforeConfigAndStart()
    {
        ControllerFixture f;
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(1000), uniform(1000)})));
        QVERIFY(isNak(f.send(MsgType::Start), Code::NotConfigured));
        f.tick(10);
        QVERIFY(!f.controller.servosPowered());
        QCOMPARE(f.platform.pulses[0], uint16_t(0));
        QVERIFY(f.configureAll(fastJoint()));
        f.tick(10);
        QCOMPARE(f.controller.state(), State::Idle);
        QCOMPARE(f.platform.pulses[0], uint16_t(0));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick();
        QVERIFY(f.controller.servosPowered());
        QCOMPARE(f.platform.pulses[0], uint16_t(3200)); // 1500 us + 10 us/deg · 10 deg
    }

    void startNeedsSetpoints()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll());
        QVERIFY(isNak(f.send(MsgType::Start), Code::BufferEmpty));
        QCOMPARE(f.controller.state(), State::Idle);
    }

    void batchPlayedOnePerTick()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        std::vector<Pose> poses;
        for (int k = 0; k < 8; ++k)
            poses.push_back({int16_t(100 * k), int16_t(-50 * k), 0, int16_t(7 * k), int16_t(-k)});
        const auto ack = f.sendSetpoints(500, poses);
        QVERIFY(isAck(ack));
        QCOMPARE(ackOf(ack[0]).nextSeq, uint16_t(508));
        QCOMPARE(ackOf(ack[0]).freeSetpoints, uint8_t(56));
        QVERIFY(isAck(f.send(MsgType::Start)));
        for (int k = 0; k < 8; ++k) {
            f.tick();
            QCOMPARE(f.commanded(), poses[size_t(k)]);
            QCOMPARE(f.platform.pulses[0], uint16_t(3000 + 20 * k)); // 10 us/deg = 0.2 ticks/cdeg
            QCOMPARE(f.platform.pulses[1], uint16_t(3000 - 10 * k));
        }
        const proto::Status s = f.controller.status();
        QCOMPARE(s.lastApplied, uint16_t(507));
        QCOMPARE(s.bufferFill, uint8_t(0));
        QCOMPARE(s.rateLimited, uint16_t(0));
    }

    void clampsToLimits_data()
    {
        QTest::addColumn<int>("target");
        QTest::addColumn<int>("commanded");
        QTest::addColumn<int>("pulse");
        QTest::newRow("inside") << 3000 << 3000 << 3600;
        QTest::newRow("above max angle 45 deg") << 9000 << 4500 << 3800;
        QTest::newRow("below min angle -30 deg") << -32768 << -3000 << 2400;
    }

    void clampsToLimits()
    {
        QFETCH(int, target);
        QFETCH(int, commanded);
        QFETCH(int, pulse);
        ControllerFixture f;
        proto::JointConfig c = fastJoint();
        c.minAngleCdeg = -3000;
        c.maxAngleCdeg = 4500;
        c.maxPulseUs = 1900; // below the 45 deg pulse (1950 us): the pulse clamp acts too
        QVERIFY(f.configureAll(c));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(int16_t(target))})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick();
        QCOMPARE(int(f.commanded()[2]), commanded);
        QCOMPARE(int(f.platform.pulses[2]), pulse);
        QCOMPARE(int(f.controller.status().clamped), target == commanded ? 0 : 1);
    }

    void limitsVelocityPerTick()
    {
        ControllerFixture f;
        proto::JointConfig c;
        c.maxVelocityCdegS = 6000; // 60 deg/s → 1.2 deg per 20 ms
        QVERIFY(f.configureAll(c));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(0), uniform(1000), uniform(1000), uniform(1000),
                                          uniform(1000), uniform(1000), uniform(1000), uniform(1000)})));
        QVERIFY(isAck(f.sendSetpoints(8, {uniform(1000), uniform(1000), uniform(-1000)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        const int expected[] = {0, 120, 240, 360, 480, 600, 720, 840, 960, 1000, 880};
        for (int k = 0; k < 11; ++k) {
            f.tick();
            QCOMPARE(int(f.commanded()[0]), expected[k]);
        }
        QCOMPARE(f.controller.status().rateLimited, uint16_t(9));
    }

    void limitsHoldForRandomTargetsProperty()
    {
        std::mt19937 rng(propertySeed());
        ControllerFixture f;
        proto::JointConfig c;
        c.minAngleCdeg = -4000;
        c.maxAngleCdeg = 6000;
        c.maxVelocityCdegS = 9000; // 180 cdeg per tick
        QVERIFY(f.configureAll(c));
        uint16_t seq = 0;
        bool started = false;
        Pose previous{};
        for (int batch = 0; batch < propertyCases(); ++batch) {
            std::vector<Pose> poses(1 + rng() % 8);
            for (auto &p : poses)
                for (auto &a : p)
                    a = int16_t(rng());
            QVERIFY(isAck(f.sendSetpoints(seq, poses)));
            seq = uint16_t(seq + poses.size());
            if (!started) {
                QVERIFY(isAck(f.send(MsgType::Start)));
                f.tick();
                previous = f.commanded();
                started = true;
            }
            for (size_t k = 0; k < poses.size(); ++k) {
                f.tick();
                const Pose now = f.commanded();
                for (int j = 0; j < proto::kJointCount; ++j) {
                    QVERIFY(now[j] >= -4000 && now[j] <= 6000);
                    QVERIFY(std::abs(now[j] - previous[j]) <= 180);
                }
                previous = now;
            }
        }
        QCOMPARE(f.controller.state(), State::Running);
    }

    void underrunHoldsAndIsReported()
    {
        ControllerFixture f;
        QVERIFY(f.configureAll(fastJoint()));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(100), uniform(200)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick(2);
        QCOMPARE(f.commanded(), uniform(200));
        f.tick(3); // starved for 3 ticks: one underrun
        QCOMPARE(f.commanded(), uniform(200));
        QCOMPARE(f.platform.pulses[4], uint16_t(3040));
        proto::Status s = lastStatus(f);
        QVERIFY(s.flags & proto::kFlagStarved);
        QCOMPARE(s.underruns, uint16_t(1));
        QCOMPARE(s.state, State::Running);
        QVERIFY(isAck(f.sendSetpoints(2, {uniform(300)})));
        f.tick();
        QCOMPARE(f.commanded(), uniform(300));
        s = f.controller.status();
        QVERIFY(!(s.flags & proto::kFlagStarved));
        QCOMPARE(s.lastApplied, uint16_t(2));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestController)
#include "tst_controller.moc"
