// PROTOCOL.md and the controller agree, point by point: the NAK of an intact frame echoes
// its seq and type, every intact host frame is a heartbeat and nothing else is, which
// error wins, what STATUS calls commanded, that a held servo keeps its pulse through a new
// CONFIG, and where host silence counts from.

#include "common/testmain.h"
#include "controllerfixture.h"

#include <QtTest/QTest>

using namespace spoonbot::test;
using proto::Code;
using proto::MsgType;
using proto::State;

Q_DECLARE_METATYPE(proto::Code)

namespace {

//! A SETPOINTS body of `length` zero bytes with `count` in its count byte.
QByteArray setpointsBody(uint8_t count, int length)
{
    QByteArray body(length, '\0');
    if (length > 2)
        body[2] = static_cast<char>(count);
    return body;
}

std::vector<uint8_t> bytesOf(const QByteArray &body)
{
    return {body.begin(), body.end()};
}

template <typename Message>
QByteArray bodyOf(const Message &message)
{
    uint8_t body[proto::kMaxBodyBytes];
    return QByteArray(reinterpret_cast<const char *>(body), message.pack(body));
}

//! Configures every joint with fastJoint(), buffers a ramp of `count` setpoints (joint
//! angles 10·k cdeg, distinct every tick) and STARTs.
void startRamp(ControllerFixture &f, int count)
{
    QVERIFY(f.configureAll(fastJoint()));
    for (int first = 0; first < count; first += 8) {
        std::vector<Pose> poses;
        for (int k = first; k < std::min(count, first + 8); ++k)
            poses.push_back(uniform(int16_t(10 * k)));
        QVERIFY(isAck(f.sendSetpoints(uint16_t(first), poses)));
    }
    QVERIFY(isAck(f.send(MsgType::Start)));
}

} // namespace

class TestControllerProtocol : public QObject
{
    Q_OBJECT

private slots:
    void nakOfAnIntactFrameEchoesItsSeqAndType_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<QByteArray>("body");
        QTest::addColumn<proto::Code>("error");
        QTest::newRow("START with a body") << 0x13 << QByteArray(1, 'x') << Code::BadLength;
        QTest::newRow("HEARTBEAT with a body") << 0x18 << QByteArray(2, 'x') << Code::BadLength;
        QTest::newRow("CONFIG one byte short") << 0x11 << QByteArray(15, '\0') << Code::BadLength;
        QTest::newRow("SETPOINTS of 2 bytes") << 0x12 << setpointsBody(0, 2) << Code::BadLength;
        QTest::newRow("SETPOINTS count 2, one setpoint") << 0x12 << setpointsBody(2, 13) << Code::BadLength;
        QTest::newRow("SETPOINTS count 0") << 0x12 << setpointsBody(0, 3) << Code::BadCount;
        QTest::newRow("SETPOINTS count 9") << 0x12 << setpointsBody(9, 13) << Code::BadCount;
        QTest::newRow("unknown type 0x42") << 0x42 << QByteArray() << Code::UnknownType;
        QTest::newRow("STATUS from the host") << 0x84 << QByteArray(45, '\0') << Code::UnknownType;
        QTest::newRow("HELLO of the wrong length") << 0x80 << QByteArray(3, '\0') << Code::BadLength;
    }

    void nakOfAnIntactFrameEchoesItsSeqAndType()
    {
        QFETCH(int, type);
        QFETCH(QByteArray, body);
        QFETCH(proto::Code, error);
        ControllerFixture f;
        QVERIFY(isAck(f.send(MsgType::Heartbeat)));
        const auto replies = f.send(MsgType(type), bytesOf(body));
        QCOMPARE(int(replies.size()), 1);
        QCOMPARE(replies[0].type, kNak);
        QCOMPARE(replies[0].seq, uint8_t(2));
        QCOMPARE(f.lastSeq(), uint8_t(2));
        const proto::Nak nak = nakOf(replies[0]);
        QCOMPARE(int(nak.rejectedType), type);
        QCOMPARE(nak.error, error);
    }

    void anIntactStopWithABodyStillStops()
    {
        ControllerFixture f;
        startRamp(f, 8);
        f.tick(2);
        const auto replies = f.send(MsgType::Stop, {0x55});
        QVERIFY(isAck(replies));
        QCOMPARE(replies[0].seq, f.lastSeq());
        QCOMPARE(f.controller.state(), State::Stopped);
        const Pose held = f.commanded();
        f.tick(3);
        QCOMPARE(f.commanded(), held);
        QCOMPARE(f.controller.status().rxMessageErrors, uint16_t(1));
    }

    void damagedFramesAreNakedAnonymously()
    {
        ControllerFixture f;
        std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
        wire.resize(proto::encodeFrame(MsgType::Start, 77, nullptr, 0, wire.data(), uint16_t(wire.size())));
        wire[wire.size() - 2] ^= 0x40; // a CRC byte: type and seq look fine but cannot be trusted
        const auto replies = f.feed(wire);
        QVERIFY(isNak(replies, Code::FrameCrc));
        QCOMPARE(replies[0].seq, uint8_t(0));
        QCOMPARE(nakOf(replies[0]).rejectedType, uint8_t(0));
    }

    void everyIntactHostFrameIsAHeartbeat_data()
    {
        QTest::addColumn<int>("type"); // -1: a HEARTBEAT with a damaged CRC
        QTest::addColumn<QByteArray>("body");
        QTest::addColumn<bool>("keepsRunning");
        proto::Setpoints replayed;
        replayed.firstSeq = 0;
        replayed.count = 1;
        QTest::newRow("HEARTBEAT") << 0x18 << QByteArray() << true;
        QTest::newRow("HELLO_REQUEST") << 0x10 << QByteArray() << true;
        QTest::newRow("SETPOINTS NAKed SEQ_REPLAY") << 0x12 << bodyOf(replayed) << true;
        QTest::newRow("CONFIG NAKed BUSY") << 0x11 << bodyOf(proto::Config()) << true;
        QTest::newRow("START NAKed BAD_LENGTH") << 0x13 << QByteArray(1, 'x') << true;
        QTest::newRow("SETPOINTS NAKed BAD_COUNT") << 0x12 << setpointsBody(0, 3) << true;
        QTest::newRow("damaged HEARTBEAT") << -1 << QByteArray() << false;
        QTest::newRow("unknown type 0x42") << 0x42 << QByteArray() << false;
        QTest::newRow("own STATUS echoed back") << 0x84 << QByteArray(45, '\0') << false;
        QTest::newRow("own ACK echoed back") << 0x81 << QByteArray(5, '\0') << false;
    }

    void everyIntactHostFrameIsAHeartbeat()
    {
        QFETCH(int, type);
        QFETCH(QByteArray, body);
        QFETCH(bool, keepsRunning);
        ControllerFixture f;
        startRamp(f, 40); // 800 ms of setpoints
        for (int i = 0; i < 6; ++i) {
            f.tick(5); // 100 ms: the heartbeat interval
            if (type >= 0) {
                QCOMPARE(int(f.send(MsgType(type), bytesOf(body)).size()), 1);
                continue;
            }
            std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
            wire.resize(proto::encodeFrame(MsgType::Heartbeat, 9, nullptr, 0, wire.data(), uint16_t(wire.size())));
            wire[wire.size() - 2] ^= 0x01;
            QVERIFY(isNak(f.feed(wire), Code::FrameCrc));
        }
        QCOMPARE(f.controller.state(), keepsRunning ? State::Running : State::Fault);
        QCOMPARE(f.controller.fault(), keepsRunning ? Code::Ok : Code::HostSilent);
    }

    void errorPrecedenceIsTheSpecs()
    {
        ControllerFixture f;
        QVERIFY(isNak(f.send(MsgType::Start), Code::NotConfigured)); // nor anything buffered
        QVERIFY(isNak(f.send(MsgType::Setpoints, bytesOf(setpointsBody(9, 7))), Code::BadCount));
        QVERIFY(isNak(f.send(MsgType::Setpoints, bytesOf(setpointsBody(0, 2))), Code::BadLength));
        proto::Config bad;
        bad.joint = 7;
        bad.config.minPulseUs = 3000; // and a pulse range that is wrong too
        QVERIFY(isNak(f.sendMessage(bad), Code::ConfigJoint));
        bad.joint = 1;
        bad.config.usPerDegX100 = 0;
        QVERIFY(isNak(f.sendMessage(bad), Code::ConfigPulse));
        for (uint16_t first = 0; first < 64; first += 8)
            QVERIFY(isAck(f.sendSetpoints(first, std::vector<Pose>(8, uniform(0)))));
        QVERIFY(isNak(f.sendSetpoints(100, {uniform(0)}), Code::SeqGap)); // and no room
        QVERIFY(isNak(f.sendSetpoints(10, {uniform(0)}), Code::SeqReplay));
        QVERIFY(f.configureAll());
        QVERIFY(isAck(f.send(MsgType::Start)));
        QVERIFY(isNak(f.sendMessage(bad), Code::Busy));
        QVERIFY(isNak(f.send(MsgType::Start), Code::BadState));
        QVERIFY(isAck(f.send(MsgType::Stop)));
        QVERIFY(isNak(f.sendMessage(bad), Code::Stopped));
        QVERIFY(isNak(f.send(MsgType::Start), Code::Stopped));
        QVERIFY(isNak(f.send(MsgType::Pause), Code::Stopped));
        QVERIFY(isNak(f.sendSetpoints(64, {uniform(0)}), Code::Stopped));
    }

    void statusCommandedIsBeforeThePulseClamp()
    {
        ControllerFixture f;
        proto::JointConfig c = fastJoint();
        c.maxPulseUs = 1900; // 60 deg maps to 2100 us
        QVERIFY(f.configureAll(c));
        QVERIFY(isAck(f.sendSetpoints(0, {uniform(6000)})));
        QVERIFY(isAck(f.send(MsgType::Start)));
        f.tick();
        const proto::Status s = f.controller.status();
        for (int j = 0; j < proto::kJointCount; ++j) {
            QCOMPARE(s.commandedCdeg[j], int16_t(6000));
            QCOMPARE(f.platform.pulses[size_t(j)], uint16_t(3800));
        }
        QCOMPARE(s.clamped, uint16_t(0));
    }

    void aHeldServoIsNotRecalibrated()
    {
        ControllerFixture f;
        startRamp(f, 4);
        f.tick(4);
        QVERIFY(isAck(f.send(MsgType::Stop)));
        QVERIFY(isAck(f.send(MsgType::Clear))); // IDLE, still holding 30 cdeg
        const auto held = f.platform.pulses;
        proto::Config config;
        config.joint = 2;
        config.config = fastJoint();
        QCOMPARE(f.sendMessage(config)[0].type, uint8_t(MsgType::ConfigAck)); // the same
        config.config.maxVelocityCdegS = 3000;
        QCOMPARE(f.sendMessage(config)[0].type, uint8_t(MsgType::ConfigAck)); // same pulse
        config.config.minAngleCdeg = 3100; // would leave the held 30 cdeg outside
        QVERIFY(isNak(f.sendMessage(config), Code::Busy));
        config.config.minAngleCdeg = -9000;
        config.config.zeroPulseUs = 1600;
        const auto refused = f.sendMessage(config);
        QVERIFY(isNak(refused, Code::Busy));
        QCOMPARE(nakOf(refused[0]).joint, uint8_t(2));
        f.tick(3);
        QCOMPARE(f.platform.pulses, held);
        QCOMPARE(f.controller.jointConfig(2).maxVelocityCdegS, uint16_t(3000));
    }

    void hostSilenceCountsFromTheLastByte()
    {
        ControllerFixture f;
        startRamp(f, 40);
        f.tick(2);
        f.platform.byteAgeMs = 7; // the main loop decoded the frame 7 ms after its last byte
        QVERIFY(isAck(f.send(MsgType::Heartbeat)));
        const uint32_t byteMs = f.platform.nowMs - 7;
        while (f.platform.nowMs < byteMs + 299) {
            ++f.platform.nowMs;
            f.controller.poll();
            QCOMPARE(f.controller.state(), State::Running);
        }
        ++f.platform.nowMs;
        f.controller.poll();
        QCOMPARE(f.controller.state(), State::Fault);
    }

    void lastPlayedTickIsWithin300msOfTheLastByte()
    {
        // For every phase of the last byte against the 20 ms tick: the last setpoint is
        // played at a tick before 300 ms and the first held tick comes by 320 ms (the
        // pulse frames follow each tick by one frame: PROTOCOL.md's 300 + 20 + 1 ms).
        for (uint32_t phaseMs = 0; phaseMs < proto::kServoPeriodMs; ++phaseMs) {
            ControllerFixture f;
            startRamp(f, 40);
            f.tick();
            f.platform.nowMs += phaseMs;
            QVERIFY(isAck(f.send(MsgType::Heartbeat)));
            const uint32_t byteMs = f.platform.nowMs;
            uint32_t lastPlayedMs = 0;
            uint32_t firstHeldMs = 0;
            while (firstHeldMs == 0) {
                ++f.platform.nowMs;
                f.controller.poll();
                if ((f.platform.nowMs - byteMs + phaseMs) % proto::kServoPeriodMs != 0)
                    continue;
                const int16_t before = f.controller.commandedCdeg(0);
                f.controller.servoTick();
                if (f.controller.commandedCdeg(0) != before)
                    lastPlayedMs = f.platform.nowMs;
                else
                    firstHeldMs = f.platform.nowMs;
            }
            QVERIFY2(lastPlayedMs - byteMs < proto::kHostTimeoutMs, qPrintable(QString::number(phaseMs)));
            QVERIFY2(firstHeldMs - byteMs <= proto::kHostTimeoutMs + proto::kServoPeriodMs,
                     qPrintable(QString::number(phaseMs)));
            QCOMPARE(f.controller.fault(), Code::HostSilent);
        }
    }
};

SPOONBOT_TEST_MAIN_CORE(TestControllerProtocol)
#include "tst_controllerprotocol.moc"
