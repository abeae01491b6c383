// Message pack/unpack: field layout of PROTOCOL.md, round trips of every type through the
// whole codec, and the "no '!!!' on the wire" property over all message types.

#include "common/testmain.h"
#include "protocoltestutil.h"
#include "protocol/messages.h"

#include <QtTest/QTest>

#include <random>

using namespace spoonbot::test;
using proto::Code;
using proto::MsgType;

Q_DECLARE_METATYPE(proto::Code)

namespace {

//! Random values with many 0x21, 0x7D and 0x00 bytes: the worst case for the escape layer.
class Filler
{
public:
    explicit Filler(uint32_t seed) : m_rng(seed) {}
    uint8_t u8()
    {
        switch (m_rng() % 4) {
        case 0: return 0x21;
        case 1: return 0x7D;
        case 2: return 0x00;
        default: return static_cast<uint8_t>(m_rng());
        }
    }
    uint16_t u16() { return static_cast<uint16_t>(u8() | (u8() << 8)); }
    int16_t i16() { return static_cast<int16_t>(u16()); }
    uint32_t u32() { return u16() | (static_cast<uint32_t>(u16()) << 16); }

private:
    std::mt19937 m_rng;
};

proto::Hello randomHello(Filler &f)
{
    proto::Hello m;
    m.protocolVersion = f.u8(); m.firmwareMajor = f.u8(); m.firmwareMinor = f.u8();
    m.firmwarePatch = f.u8(); m.jointCount = f.u8(); m.bufferSetpoints = f.u16();
    m.bufferBytes = f.u16(); m.servoPeriodMs = f.u8(); m.hostTimeoutMs = f.u16();
    m.maxSetpointsPerFrame = f.u8(); m.configuredMask = f.u8(); m.settingsCrc = f.u16();
    return m;
}

proto::Config randomConfig(Filler &f)
{
    proto::Config m;
    m.joint = f.u8();
    m.config.zeroPulseUs = f.u16(); m.config.usPerDegX100 = f.u16();
    m.config.direction = static_cast<int8_t>(f.u8()); m.config.minPulseUs = f.u16();
    m.config.maxPulseUs = f.u16(); m.config.minAngleCdeg = f.i16();
    m.config.maxAngleCdeg = f.i16(); m.config.maxVelocityCdegS = f.u16();
    return m;
}

proto::Setpoints randomSetpoints(Filler &f, uint8_t count)
{
    proto::Setpoints m;
    m.firstSeq = f.u16();
    m.count = count;
    for (uint8_t k = 0; k < count; ++k)
        for (uint8_t j = 0; j < proto::kJointCount; ++j)
            m.angleCdeg[k][j] = f.i16();
    return m;
}

proto::Status randomStatus(Filler &f)
{
    proto::Status m;
    m.state = static_cast<proto::State>(f.u8()); m.flags = f.u8(); m.fault = static_cast<Code>(f.u8());
    for (auto &a : m.commandedCdeg) a = f.i16();
    m.bufferFill = f.u8(); m.freeSetpoints = f.u8(); m.lastApplied = f.u16(); m.nextSeq = f.u16();
    for (auto &a : m.accelMg) a = f.i16();
    m.underruns = f.u16(); m.clamped = f.u16(); m.rateLimited = f.u16(); m.rxCrcErrors = f.u16();
    m.rxFramingErrors = f.u16(); m.rxOverlong = f.u16(); m.rxMessageErrors = f.u16();
    m.txDropped = f.u16(); m.uptimeMs = f.u32();
    return m;
}

template <typename Message>
std::vector<uint8_t> packed(const Message &message)
{
    std::vector<uint8_t> body(proto::kMaxBodyBytes);
    body.resize(message.pack(body.data()));
    return body;
}

//! Encodes, decodes and unpacks `message`; returns the unpacked copy's body bytes.
template <typename Message>
std::vector<uint8_t> throughTheWire(const Message &message, std::vector<uint8_t> &wire)
{
    wire = encodeMessage(message, 0x21);
    proto::FrameDecoder decoder;
    const auto results = decodeAll(decoder, wire);
    if (results.size() != 1 || !results[0].ok || results[0].type != uint8_t(Message::kType))
        return {};
    Message copy;
    if (!copy.unpack(results[0].body.data(), uint8_t(results[0].body.size())))
        return {};
    return packed(copy);
}

} // namespace

class TestMessages : public QObject
{
    Q_OBJECT

private slots:
    void bodySizesMatchTheSpec()
    {
        QCOMPARE(int(packed(proto::Hello()).size()), 16);
        QCOMPARE(int(packed(proto::Config()).size()), 16);
        QCOMPARE(int(packed(proto::ConfigAck()).size()), 4);
        QCOMPARE(int(packed(proto::Ack()).size()), 5);
        QCOMPARE(int(packed(proto::Nak()).size()), 7);
        QCOMPARE(int(packed(proto::Status()).size()), 45);
        QCOMPARE(int(proto::kMaxWireFrameBytes), 177);
    }

    void littleEndianLayout()
    {
        proto::Setpoints s;
        s.firstSeq = 0x1234;
        s.count = 1;
        s.angleCdeg[0][0] = -2; // 0xFFFE
        s.angleCdeg[0][4] = 10150; // 101.50 deg = 0x27A6
        const auto body = packed(s);
        QCOMPARE(int(body.size()), 13);
        QCOMPARE(body[0], uint8_t(0x34));
        QCOMPARE(body[1], uint8_t(0x12));
        QCOMPARE(body[2], uint8_t(1));
        QCOMPARE(body[3], uint8_t(0xFE));
        QCOMPARE(body[4], uint8_t(0xFF));
        QCOMPARE(body[11], uint8_t(0xA6));
        QCOMPARE(body[12], uint8_t(0x27));

        proto::Status st;
        st.uptimeMs = 0x01020304;
        st.underruns = 0xBEEF;
        const auto sb = packed(st);
        QCOMPARE(sb[25], uint8_t(0xEF));
        QCOMPARE(sb[26], uint8_t(0xBE));
        QCOMPARE(sb[41], uint8_t(0x04));
        QCOMPARE(sb[44], uint8_t(0x01));
    }

    void everyTypeRoundTripsProperty()
    {
        Filler f(propertySeed());
        std::vector<uint8_t> wire;
        for (int c = 0; c < propertyCases(); ++c) {
            const auto hello = randomHello(f);
            QCOMPARE(throughTheWire(hello, wire), packed(hello));
            const auto config = randomConfig(f);
            QCOMPARE(throughTheWire(config, wire), packed(config));
            proto::ConfigAck configAck;
            configAck.joint = f.u8(); configAck.configuredMask = f.u8(); configAck.settingsCrc = f.u16();
            QCOMPARE(throughTheWire(configAck, wire), packed(configAck));
            const auto setpoints = randomSetpoints(f, uint8_t(1 + c % proto::kMaxSetpointsPerFrame));
            QCOMPARE(throughTheWire(setpoints, wire), packed(setpoints));
            proto::Ack ack;
            ack.ackedType = f.u8(); ack.state = proto::State(f.u8()); ack.freeSetpoints = f.u8(); ack.nextSeq = f.u16();
            QCOMPARE(throughTheWire(ack, wire), packed(ack));
            proto::Nak nak;
            nak.rejectedType = f.u8(); nak.error = Code(f.u8()); nak.joint = f.u8();
            nak.state = proto::State(f.u8()); nak.freeSetpoints = f.u8(); nak.nextSeq = f.u16();
            QCOMPARE(throughTheWire(nak, wire), packed(nak));
            const auto status = randomStatus(f);
            QCOMPARE(throughTheWire(status, wire), packed(status));
        }
    }

    void unpackedFieldsAreExact()
    {
        Filler f(propertySeed());
        const auto original = randomSetpoints(f, 8);
        proto::Setpoints copy;
        const auto body = packed(original);
        QVERIFY(copy.unpack(body.data(), uint8_t(body.size())));
        QCOMPARE(copy.firstSeq, original.firstSeq);
        QCOMPARE(copy.count, original.count);
        for (int k = 0; k < 8; ++k)
            for (int j = 0; j < proto::kJointCount; ++j)
                QCOMPARE(copy.angleCdeg[k][j], original.angleCdeg[k][j]);
        const auto status = randomStatus(f);
        proto::Status s;
        const auto sb = packed(status);
        QVERIFY(s.unpack(sb.data(), uint8_t(sb.size())));
        QCOMPARE(s.uptimeMs, status.uptimeMs);
        QCOMPARE(s.accelMg[2], status.accelMg[2]);
        QCOMPARE(s.commandedCdeg[4], status.commandedCdeg[4]);
        QCOMPARE(s.txDropped, status.txDropped);
    }

    void unpackRejectsWrongLengths()
    {
        const std::vector<uint8_t> body(proto::kMaxBodyBytes, 0);
        QVERIFY(!proto::Hello().unpack(body.data(), 15));
        QVERIFY(!proto::Config().unpack(body.data(), 17));
        QVERIFY(!proto::Ack().unpack(body.data(), 4));
        QVERIFY(!proto::Nak().unpack(body.data(), 8));
        QVERIFY(!proto::Status().unpack(body.data(), 44));
        QVERIFY(!proto::Setpoints().unpack(body.data(), 13)); // count 0
    }

    void noTripleBangOnTheWireProperty()
    {
        Filler f(propertySeed() + 1);
        std::vector<uint8_t> wire;
        for (int c = 0; c < propertyCases(); ++c) {
            const std::vector<std::vector<uint8_t>> frames = {
                encodeMessage(randomHello(f), f.u8()), encodeMessage(randomConfig(f), f.u8()),
                encodeMessage(randomSetpoints(f, uint8_t(1 + c % 8)), f.u8()),
                encodeMessage(randomStatus(f), f.u8()), encodeMessage(proto::Ack(), f.u8()),
                encodeMessage(proto::Nak(), f.u8()), encodeMessage(proto::ConfigAck(), f.u8()),
                encode(MsgType::Heartbeat, f.u8(), {}), encode(MsgType::Stop, 0x21, {})};
            std::vector<uint8_t> stream;
            for (const auto &frame : frames) {
                QVERIFY(!frame.empty());
                stream.insert(stream.end(), frame.begin(), frame.end());
            }
            QVERIFY(!containsTripleBang(stream));
            QCOMPARE(std::count(stream.begin(), stream.end(), uint8_t(0x21)), 0L);
        }
    }

    void jointConfigValidation_data()
    {
        QTest::addColumn<int>("field");
        QTest::addColumn<int>("value");
        QTest::addColumn<proto::Code>("code");
        // field: 0 zero, 1 scale, 2 direction, 3 minPulse, 4 maxPulse, 5 minAngle, 6 maxAngle, 7 velocity
        QTest::newRow("defaults") << -1 << 0 << Code::Ok;
        QTest::newRow("zero below min pulse") << 0 << 499 << Code::ConfigPulse;
        QTest::newRow("zero above max pulse") << 0 << 2501 << Code::ConfigPulse;
        QTest::newRow("scale 0") << 1 << 0 << Code::ConfigScale;
        QTest::newRow("direction 0") << 2 << 0 << Code::ConfigDirection;
        QTest::newRow("direction -1") << 2 << -1 << Code::Ok;
        QTest::newRow("min pulse 399 us") << 3 << 399 << Code::ConfigPulse;
        QTest::newRow("max pulse 2601 us") << 4 << 2601 << Code::ConfigPulse;
        QTest::newRow("max pulse = min pulse") << 4 << 500 << Code::ConfigPulse;
        QTest::newRow("min angle -320.01 deg") << 5 << -32001 << Code::ConfigAngle;
        QTest::newRow("max angle 185 deg") << 6 << 18500 << Code::Ok;
        QTest::newRow("max angle 320.01 deg") << 6 << 32001 << Code::ConfigAngle;
        QTest::newRow("max angle below min") << 6 << -9000 << Code::ConfigAngle;
        QTest::newRow("velocity 0.49 deg/s") << 7 << 49 << Code::ConfigVelocity;
        QTest::newRow("velocity 0.5 deg/s") << 7 << 50 << Code::Ok;
        QTest::newRow("velocity 600.01 deg/s") << 7 << 60001 << Code::ConfigVelocity;
    }

    void jointConfigValidation()
    {
        QFETCH(int, field);
        QFETCH(int, value);
        QFETCH(proto::Code, code);
        proto::JointConfig c;
        switch (field) {
        case 0: c.zeroPulseUs = uint16_t(value); break;
        case 1: c.usPerDegX100 = uint16_t(value); break;
        case 2: c.direction = int8_t(value); break;
        case 3: c.minPulseUs = uint16_t(value); break;
        case 4: c.maxPulseUs = uint16_t(value); break;
        case 5: c.minAngleCdeg = int16_t(value); break;
        case 6: c.maxAngleCdeg = int16_t(value); break;
        case 7: c.maxVelocityCdegS = uint16_t(value); break;
        default: break;
        }
        QCOMPARE(proto::checkJointConfig(c), code);
    }

    void codeNames()
    {
        QCOMPARE(QString(proto::codeName(Code::SeqReplay)), QString("seq_replay"));
        QCOMPARE(QString(proto::codeName(Code::HostSilent)), QString("host_silent"));
        QCOMPARE(QString(proto::codeName(Code(200))), QString("unknown"));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestMessages)
#include "tst_messages.moc"
