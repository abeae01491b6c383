// The real firmware on an emulated ATmega2560: handshake, configuration, and frames the
// firmware must refuse (garbage, truncated, corrupted, overlong, replayed) without moving.

#include "hiltestsupport.h"
#include "common/testmain.h"

#include <cmath>

#include "logic/controller.h"

using namespace spoonbot::test;

class TestHilLink : public QObject
{
    Q_OBJECT

private slots:
    void init() { HIL_START(m_session); }
    void cleanup() { m_session.reset(); }

    void helloDescribesTheFirmware();
    void statusReportsTheImuAtRest();
    void configIsAcknowledgedAndStored();
    void invalidConfigIsRefusedNamingTheJoint();
    void badFramesAreNakedWithoutMotion_data();
    void badFramesAreNakedWithoutMotion();

private:
    std::unique_ptr<HilSession> m_session;
};

void TestHilLink::helloDescribesTheFirmware()
{
    const proto::Hello &hello = m_session->hello();
    QCOMPARE(hello.protocolVersion, proto::kProtocolVersion);
    QCOMPARE(hello.firmwareMajor, fw::kFirmwareVersionMajor);
    QCOMPARE(hello.firmwareMinor, fw::kFirmwareVersionMinor);
    QCOMPARE(hello.firmwarePatch, fw::kFirmwareVersionPatch);
    QCOMPARE(hello.jointCount, uint8_t{5});
    QCOMPARE(hello.servoPeriodMs, uint8_t{20});
    QCOMPARE(hello.hostTimeoutMs, uint16_t{300});
    QCOMPARE(hello.maxSetpointsPerFrame, uint8_t{8});
    QCOMPARE(hello.bufferBytes, uint16_t{255}); // the AVR receive ring, one slot kept empty
    QVERIFY(hello.bufferSetpoints >= 8);
    QCOMPARE(hello.configuredMask, uint8_t{0}); // blank EEPROM
}

void TestHilLink::statusReportsTheImuAtRest()
{
    // The harness's MPU6050 (tst_hilimu tests it in depth; a missing one there too): the
    // firmware wakes it and reports 1 g on the arm at rest.
    m_session->setHeartbeat(true);
    const auto status = m_session->waitStatus(0, [](const proto::Status &s) { return s.flags & proto::kFlagImuOk; });
    QVERIFY(status);
    const double magnitudeMg = std::hypot(status->accelMg[0], status->accelMg[1], status->accelMg[2]);
    QVERIFY2(std::abs(magnitudeMg - 1000.0) <= 40.0, qPrintable(QString::number(magnitudeMg)));
    QVERIFY(status->uptimeMs > 0);
}

void TestHilLink::configIsAcknowledgedAndStored()
{
    uint8_t expectedMask = 0;
    uint16_t settingsCrc = 0;
    for (uint8_t joint = 0; joint < proto::kJointCount; ++joint) {
        proto::Config config;
        config.joint = joint;
        config.config = roomyConfig();
        config.config.direction = joint % 2 == 0 ? 1 : -1;
        const auto reply = m_session->waitReply(m_session->send(config));
        QVERIFY(reply);
        const auto ack = unpackFrame<proto::ConfigAck>(*reply);
        QVERIFY2(ack, "CONFIG must be answered by CONFIG_ACK");
        expectedMask = static_cast<uint8_t>(expectedMask | 1u << joint);
        QCOMPARE(ack->joint, joint);
        QCOMPARE(ack->configuredMask, expectedMask);
        settingsCrc = ack->settingsCrc;
    }
    // The EEPROM block now holds the settings: a new HELLO reports them.
    const auto reply = m_session->waitReply(m_session->sendCommand(proto::MsgType::HelloRequest));
    QVERIFY(reply);
    const auto hello = unpackFrame<proto::Hello>(*reply);
    QVERIFY(hello);
    QCOMPARE(hello->configuredMask, uint8_t{0x1F});
    QCOMPARE(hello->settingsCrc, settingsCrc);
}

void TestHilLink::invalidConfigIsRefusedNamingTheJoint()
{
    proto::Config config;
    config.joint = 3;
    config.config = roomyConfig();
    config.config.minPulseUs = 300; // below the 400 us floor
    const auto reply = m_session->waitReply(m_session->send(config));
    QVERIFY(reply);
    const auto nak = unpackFrame<proto::Nak>(*reply);
    QVERIFY(nak);
    QCOMPARE(nak->rejectedType, static_cast<uint8_t>(proto::MsgType::Config));
    QCOMPARE(nak->error, proto::Code::ConfigPulse);
    QCOMPARE(nak->joint, uint8_t{3});
}

void TestHilLink::badFramesAreNakedWithoutMotion_data()
{
    QTest::addColumn<QByteArray>("wire");
    QTest::addColumn<int>("expected"); // proto::Code of the NAK, -1 = any framing error

    // A valid SETPOINTS frame (a step far from the pose being held) to damage.
    proto::Setpoints step;
    step.firstSeq = 0;
    step.count = 1;
    for (int j = 0; j < proto::kJointCount; ++j)
        step.angleCdeg[0][j] = 4500;
    uint8_t wire[proto::kMaxWireFrameBytes];
    const QByteArray good(reinterpret_cast<const char *>(wire),
                          proto::encodeMessage(step, 77, wire, sizeof wire));

    QByteArray corrupted = good;
    corrupted[good.size() / 2] = static_cast<char>(corrupted[good.size() / 2] ^ 0x10);
    QTest::newRow("garbage") << QByteArray::fromHex("55aa1337c0ffee425a00") << -1;
    QTest::newRow("truncated") << good.left(good.size() - 4).append('\0') << -1;
    QTest::newRow("corrupted byte") << corrupted << int(proto::Code::FrameCrc);
    QTest::newRow("overlong") << QByteArray(200, '\x42').append('\0')
                              << int(proto::Code::FrameOverlong);
    QTest::newRow("raw bang") << QByteArray("\x05\x21\x22\x23\x24", 5).append('\0')
                              << int(proto::Code::FrameCobs);
}

void TestHilLink::badFramesAreNakedWithoutMotion()
{
    QFETCH(QByteArray, wire);
    QFETCH(int, expected);

    // Hold a known pose (playing ends in an underrun: RUNNING, holding).
    QVERIFY(m_session->configureAll(roomyConfig()));
    m_session->setHeartbeat(true);
    QVERIFY(m_session->stream(ramp(3, 100), 0, 3));
    const auto holding = m_session->waitStatus(m_session->frameCount(), [](const proto::Status &s) {
        return (s.flags & proto::kFlagStarved) != 0;
    });
    QVERIFY(holding);
    // The last setpoint is emitted a frame after its tick: let its report arrive.
    QVERIFY(m_session->waitUntilUs(m_session->nowUs() + 3 * 20000.0));
    const int pwmBefore = int(m_session->pwm().size());

    const int from = m_session->frameCount();
    m_session->sendRaw(wire);
    const auto nak = m_session->waitAnonymousNak(from);
    QVERIFY2(nak, "every damaged frame gets exactly one NAK");
    if (expected >= 0)
        QCOMPARE(int(nak->error), expected);
    else
        QVERIFY(nak->error >= proto::Code::FrameCrc && nak->error <= proto::Code::BadLength);

    // A replayed SETPOINTS (seq 0 was played) is refused too, with the next expected seq.
    proto::Setpoints replay;
    replay.firstSeq = 0;
    replay.count = 1;
    const auto reply = m_session->waitReply(m_session->send(replay));
    QVERIFY(reply);
    const auto replayNak = unpackFrame<proto::Nak>(*reply);
    QVERIFY(replayNak);
    QCOMPARE(replayNak->error, proto::Code::SeqReplay);
    QCOMPARE(replayNak->nextSeq, uint16_t{3});

    // Nothing moved: no new pulse widths and the same commanded pose.
    const auto after = m_session->waitStatus(m_session->frameCount(),
                                             [](const proto::Status &) { return true; });
    QVERIFY(after);
    QCOMPARE(int(m_session->pwm().size()), pwmBefore);
    for (int j = 0; j < proto::kJointCount; ++j)
        QCOMPARE(after->commandedCdeg[j], holding->commandedCdeg[j]);
    QCOMPARE(after->state, proto::State::Running);
}

SPOONBOT_TEST_MAIN_CORE(TestHilLink)
#include "tst_hillink.moc"
