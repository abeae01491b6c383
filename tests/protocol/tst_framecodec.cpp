// CRC, COBS, the '!' escape and the streaming decoder.

#include "common/testmain.h"
#include "protocoltestutil.h"
#include "protocol/cobs.h"
#include "protocol/crc16.h"
#include "protocol/messages.h"
#include "protocol/sequence.h"

#include <QtTest/QTest>

#include <algorithm>
#include <random>

using namespace spoonbot::test;
using proto::Code;
using proto::MsgType;

Q_DECLARE_METATYPE(proto::Code)

namespace {

std::vector<uint8_t> bytes(std::initializer_list<int> values)
{
    std::vector<uint8_t> out;
    for (int v : values)
        out.push_back(static_cast<uint8_t>(v));
    return out;
}

std::vector<uint8_t> cobsEncode(const std::vector<uint8_t> &in)
{
    std::vector<uint8_t> out(in.size() + in.size() / 254 + 2);
    proto::CobsWriter writer(out.data(), static_cast<uint16_t>(out.size()));
    for (uint8_t b : in)
        writer.put(b);
    out.resize(writer.finish());
    return out;
}

std::vector<uint8_t> setpointsBody(uint16_t firstSeq, uint8_t count, int16_t value)
{
    proto::Setpoints s;
    s.firstSeq = firstSeq;
    s.count = count;
    for (uint8_t k = 0; k < count; ++k)
        for (uint8_t j = 0; j < proto::kJointCount; ++j)
            s.angleCdeg[k][j] = static_cast<int16_t>(value + 100 * k + j);
    std::vector<uint8_t> body(proto::kMaxBodyBytes);
    body.resize(s.pack(body.data()));
    return body;
}

} // namespace

class TestFrameCodec : public QObject
{
    Q_OBJECT

private slots:
    void crcCheckValue()
    {
        const char *check = "123456789";
        QCOMPARE(proto::crc16(reinterpret_cast<const uint8_t *>(check), 9), uint16_t(0x6F91));
        QCOMPARE(proto::crc16(nullptr, 0), uint16_t(0xFFFF));
    }

    void crcMatchesQtIso3309()
    {
        std::mt19937 rng(propertySeed());
        for (int c = 0; c < propertyCases(); ++c) {
            QByteArray data(static_cast<int>(rng() % 300), Qt::Uninitialized);
            for (auto &ch : data)
                ch = static_cast<char>(rng());
            const uint16_t qt = static_cast<uint16_t>(~qChecksum(data, Qt::ChecksumIso3309));
            QCOMPARE(proto::crc16(reinterpret_cast<const uint8_t *>(data.constData()),
                                  static_cast<uint16_t>(data.size())), qt);
        }
    }

    void cobsKnownVectors_data()
    {
        QTest::addColumn<std::vector<uint8_t>>("raw");
        QTest::addColumn<std::vector<uint8_t>>("encoded");
        QTest::newRow("empty") << bytes({}) << bytes({0x01});
        QTest::newRow("one zero") << bytes({0x00}) << bytes({0x01, 0x01});
        QTest::newRow("two zeros") << bytes({0x00, 0x00}) << bytes({0x01, 0x01, 0x01});
        QTest::newRow("inner zero") << bytes({0x11, 0x22, 0x00, 0x33}) << bytes({0x03, 0x11, 0x22, 0x02, 0x33});
        QTest::newRow("no zero") << bytes({0x11, 0x22, 0x33, 0x44}) << bytes({0x05, 0x11, 0x22, 0x33, 0x44});
        QTest::newRow("trailing zero") << bytes({0x11, 0x00}) << bytes({0x02, 0x11, 0x01});
        std::vector<uint8_t> full(254), fullEncoded(1, 0xFF);
        for (int i = 0; i < 254; ++i)
            full[i] = static_cast<uint8_t>(i + 1);
        fullEncoded.insert(fullEncoded.end(), full.begin(), full.end());
        QTest::newRow("254 non-zero: one full block") << full << fullEncoded;
        std::vector<uint8_t> fullZero = full, fullZeroEncoded = fullEncoded;
        fullZero.push_back(0);
        fullZeroEncoded.insert(fullZeroEncoded.end(), {0x01, 0x01});
        QTest::newRow("254 non-zero then zero") << fullZero << fullZeroEncoded;
    }

    void cobsKnownVectors()
    {
        QFETCH(std::vector<uint8_t>, raw);
        QFETCH(std::vector<uint8_t>, encoded);
        QCOMPARE(cobsEncode(raw), encoded);
        std::vector<uint8_t> decoded = encoded;
        const int16_t length = proto::cobsDecodeInPlace(decoded.data(), static_cast<uint16_t>(decoded.size()));
        QCOMPARE(int(length), int(raw.size()));
        decoded.resize(static_cast<size_t>(length));
        QCOMPARE(decoded, raw);
    }

    void cobsRoundTripProperty()
    {
        std::mt19937 rng(propertySeed());
        for (int c = 0; c < propertyCases(); ++c) {
            const size_t n = c % 600; // every length up to 600, across block boundaries
            const unsigned zeroPercent = rng() % 101;
            std::vector<uint8_t> raw(n);
            for (auto &b : raw)
                b = (rng() % 100 < zeroPercent) ? 0 : static_cast<uint8_t>(1 + rng() % 255);
            std::vector<uint8_t> encoded = cobsEncode(raw);
            QVERIFY(std::find(encoded.begin(), encoded.end(), 0) == encoded.end());
            QVERIFY(encoded.size() <= n + 1 + n / 254);
            const int16_t length = proto::cobsDecodeInPlace(encoded.data(), static_cast<uint16_t>(encoded.size()));
            QCOMPARE(int(length), int(n));
            encoded.resize(n);
            QCOMPARE(encoded, raw);
        }
    }

    void cobsRejectsInvalid_data()
    {
        QTest::addColumn<std::vector<uint8_t>>("encoded");
        QTest::newRow("block past the end") << bytes({0x05, 0x11, 0x22});
        QTest::newRow("zero code") << bytes({0x00, 0x11});
        QTest::newRow("zero inside a block") << bytes({0x03, 0x11, 0x00});
    }

    void cobsRejectsInvalid()
    {
        QFETCH(std::vector<uint8_t>, encoded);
        QCOMPARE(int(proto::cobsDecodeInPlace(encoded.data(), static_cast<uint16_t>(encoded.size()))), -1);
    }

    void frameRoundTripProperty()
    {
        std::mt19937 rng(propertySeed());
        proto::FrameDecoder decoder;
        for (int c = 0; c < propertyCases(); ++c) {
            const uint8_t count = static_cast<uint8_t>(1 + rng() % proto::kMaxSetpointsPerFrame);
            std::vector<uint8_t> body = setpointsBody(static_cast<uint16_t>(rng()), count,
                                                      static_cast<int16_t>(rng()));
            // Bias towards the bytes the escape layer handles.
            for (size_t i = 3; i < body.size(); ++i)
                if (rng() % 3 == 0)
                    body[i] = (rng() % 2) ? 0x21 : (rng() % 2 ? 0x7D : 0x00);
            const uint8_t seq = static_cast<uint8_t>(rng());
            const std::vector<uint8_t> wire = encode(MsgType::Setpoints, seq, body);
            QVERIFY(!wire.empty());
            QVERIFY(wire.size() <= proto::maxWireBytes(static_cast<uint16_t>(body.size())));
            QCOMPARE(std::count(wire.begin(), wire.end(), uint8_t(0)), 1L);
            QCOMPARE(wire.back(), uint8_t(0));
            QCOMPARE(std::count(wire.begin(), wire.end(), uint8_t(0x21)), 0L);
            const auto results = decodeAll(decoder, wire);
            QCOMPARE(int(results.size()), 1);
            QVERIFY(results[0].ok);
            QCOMPARE(results[0].type, uint8_t(MsgType::Setpoints));
            QCOMPARE(results[0].seq, seq);
            QCOMPARE(results[0].body, body);
        }
    }

    void encoderRefusesSmallBuffer()
    {
        const std::vector<uint8_t> body = setpointsBody(1, 8, 0x2121);
        std::vector<uint8_t> wire(proto::kMaxWireFrameBytes);
        const uint16_t full = proto::encodeFrame(MsgType::Setpoints, 0, body.data(), uint8_t(body.size()),
                                                 wire.data(), uint16_t(wire.size()));
        QVERIFY(full > 0);
        QCOMPARE(proto::encodeFrame(MsgType::Setpoints, 0, body.data(), uint8_t(body.size()),
                                    wire.data(), uint16_t(full - 1)), uint16_t(0));
        QCOMPARE(proto::encodeFrame(MsgType::Setpoints, 0, body.data(), uint8_t(body.size()),
                                    wire.data(), full), full);
    }

    void decoderRejects_data()
    {
        QTest::addColumn<std::vector<uint8_t>>("stream");
        QTest::addColumn<proto::Code>("error");
        const std::vector<uint8_t> valid = encode(MsgType::Setpoints, 7, setpointsBody(3, 2, 500));
        std::vector<uint8_t> truncated(valid.begin(), valid.end() - 3);
        truncated.push_back(0);
        QTest::newRow("truncated inside the last COBS block") << truncated << Code::FrameCobs;
        QTest::newRow("raw bang") << bytes({0x03, 0x21, 0x10, 0x00}) << Code::FrameCobs;
        QTest::newRow("bad escape") << bytes({0x03, 0x7D, 0x03, 0x10, 0x00}) << Code::FrameCobs;
        QTest::newRow("escape at end") << bytes({0x03, 0x10, 0x7D, 0x00}) << Code::FrameCobs;
        QTest::newRow("bad cobs") << bytes({0x09, 0x10, 0x11, 0x00}) << Code::FrameCobs;
        QTest::newRow("short") << bytes({0x03, 0x10, 0x11, 0x00}) << Code::FrameShort;
        std::vector<uint8_t> overlong(300, 0x42);
        overlong.push_back(0);
        QTest::newRow("overlong") << overlong << Code::FrameOverlong;
        QTest::newRow("unknown type") << encode(static_cast<MsgType>(0x55), 1, {}) << Code::UnknownType;
        QTest::newRow("start with body") << encode(MsgType::Start, 1, bytes({1})) << Code::BadLength;
        QTest::newRow("config too short") << encode(MsgType::Config, 1, std::vector<uint8_t>(15)) << Code::BadLength;
        QTest::newRow("zero setpoints") << encode(MsgType::Setpoints, 1, bytes({0, 0, 0})) << Code::BadCount;
        QTest::newRow("nine setpoints") << encode(MsgType::Setpoints, 1, std::vector<uint8_t>{0, 0, 9}) << Code::BadCount;
        std::vector<uint8_t> longer = setpointsBody(1, 2, 0);
        longer.push_back(0x12);
        QTest::newRow("count disagrees with length") << encode(MsgType::Setpoints, 1, longer) << Code::BadLength;
    }

    void decoderRejects()
    {
        QFETCH(std::vector<uint8_t>, stream);
        QFETCH(proto::Code, error);
        proto::FrameDecoder decoder;
        const auto results = decodeAll(decoder, stream);
        QCOMPARE(int(results.size()), 1);
        QVERIFY(!results[0].ok);
        QCOMPARE(results[0].error, error);
        // Found after the CRC held, the header is the sender's: a NAK can echo it.
        const bool afterCrc = error == Code::UnknownType || error == Code::BadLength || error == Code::BadCount;
        QCOMPARE(decoder.intact(), afterCrc);
        if (afterCrc)
            QCOMPARE(decoder.frame().seq, uint8_t(1));
        // The decoder recovers: the next valid frame decodes.
        const auto after = decodeAll(decoder, encode(MsgType::Heartbeat, 9, {}));
        QCOMPARE(int(after.size()), 1);
        QVERIFY(after[0].ok);
        QCOMPARE(after[0].seq, uint8_t(9));
    }

    // The last code byte claims one byte more than is left. The buffer still holds that byte
    // from the frame before: a decoder that reads it would accept a frame that never came.
    void lastBlockOneByteShortIsAFramingError()
    {
        const std::vector<uint8_t> valid = encode(MsgType::Setpoints, 7, setpointsBody(3, 2, 500));
        QVERIFY(valid.end()[-2] != 0x7D && valid.end()[-3] != 0x7D); // no escape cut in half
        std::vector<uint8_t> oneShort(valid.begin(), valid.end() - 2);
        oneShort.push_back(0);
        proto::FrameDecoder decoder;
        QVERIFY(decodeAll(decoder, valid).at(0).ok);
        const auto results = decodeAll(decoder, oneShort);
        QCOMPARE(int(results.size()), 1);
        QVERIFY(!results[0].ok);
        QCOMPARE(results[0].error, Code::FrameCobs);
        QCOMPARE(int(decoder.framingErrors()), 1);
        QCOMPARE(int(decoder.crcErrors()), 0);
    }

    void cobsDecodesNoFurtherThanTheLength()
    {
        std::vector<uint8_t> stale{0x03, 0x11, 0x22, 0x01};
        QCOMPARE(int(proto::cobsDecodeInPlace(stale.data(), 2)), -1);
        const std::vector<uint8_t> twoBlocks{0x02, 0x11, 0x03, 0x22, 0x33};
        std::vector<uint8_t> cut = twoBlocks;
        QCOMPARE(int(proto::cobsDecodeInPlace(cut.data(), 4)), -1);
        std::vector<uint8_t> whole = twoBlocks;
        QCOMPARE(int(proto::cobsDecodeInPlace(whole.data(), 5)), 4); // 11 00 22 33
    }

    void decoderRejectsGarbageProperty()
    {
        std::mt19937 rng(propertySeed());
        proto::FrameDecoder decoder;
        int frames = 0;
        for (int c = 0; c < propertyCases(); ++c) {
            std::vector<uint8_t> garbage(1 + rng() % 200);
            for (auto &b : garbage)
                b = static_cast<uint8_t>(rng());
            garbage.push_back(0);
            for (const auto &r : decodeAll(decoder, garbage))
                frames += r.ok ? 1 : 0;
        }
        // A random frame passes COBS, escape, CRC and type/length checks with p < 2^-16.
        QVERIFY2(frames <= propertyCases() / 1000, qPrintable(QString::number(frames)));
    }

    void decoderIgnoresEmptyFrames()
    {
        proto::FrameDecoder decoder;
        std::vector<uint8_t> stream = {0, 0, 0};
        const auto frame = encode(MsgType::Stop, 4, {});
        stream.insert(stream.end(), frame.begin(), frame.end());
        const auto results = decodeAll(decoder, stream);
        QCOMPARE(int(results.size()), 1);
        QVERIFY(results[0].ok);
        QCOMPARE(results[0].type, uint8_t(MsgType::Stop));
    }

    void everyTruncationIsRejected()
    {
        const std::vector<uint8_t> valid = encode(MsgType::Setpoints, 5, setpointsBody(77, 8, 0x0021));
        for (size_t keep = 1; keep + 1 < valid.size(); ++keep) {
            std::vector<uint8_t> truncated(valid.begin(), valid.begin() + long(keep));
            truncated.push_back(0);
            proto::FrameDecoder decoder;
            const auto results = decodeAll(decoder, truncated);
            QCOMPARE(int(results.size()), 1);
            QVERIFY2(!results[0].ok, qPrintable(QString::number(keep)));
        }
    }

    void everySingleBitFlipIsRejected()
    {
        const std::vector<uint8_t> valid = encode(MsgType::Setpoints, 42, setpointsBody(1000, 8, 0x217D));
        for (size_t i = 0; i + 1 < valid.size(); ++i) {
            for (int bit = 0; bit < 8; ++bit) {
                std::vector<uint8_t> flipped = valid;
                flipped[i] = static_cast<uint8_t>(flipped[i] ^ (1u << bit));
                proto::FrameDecoder decoder;
                const auto results = decodeAll(decoder, flipped);
                QVERIFY(!results.empty());
                for (const auto &r : results)
                    QVERIFY2(!r.ok, qPrintable(QStringLiteral("byte %1 bit %2").arg(i).arg(bit)));
            }
        }
    }

    void sequenceCheck_data()
    {
        QTest::addColumn<int>("expected");
        QTest::addColumn<int>("first");
        QTest::addColumn<proto::Code>("code");
        QTest::newRow("in order") << 10 << 10 << Code::Ok;
        QTest::newRow("replay of the last batch") << 18 << 10 << Code::SeqReplay;
        QTest::newRow("replay by one") << 18 << 17 << Code::SeqReplay;
        QTest::newRow("gap") << 18 << 26 << Code::SeqGap;
        QTest::newRow("in order across the wrap") << 65535 << 65535 << Code::Ok;
        QTest::newRow("replay across the wrap") << 3 << 65530 << Code::SeqReplay;
        QTest::newRow("gap across the wrap") << 65530 << 3 << Code::SeqGap;
        QTest::newRow("half the range is behind") << 10 << 10 + 0x8000 << Code::SeqReplay;
        QTest::newRow("just under half is ahead") << 10 << 10 + 0x7FFF << Code::SeqGap;
    }

    void sequenceCheck()
    {
        QFETCH(int, expected);
        QFETCH(int, first);
        QFETCH(proto::Code, code);
        QCOMPARE(proto::checkSequence(uint16_t(expected), uint16_t(first)), code);
    }

    void errorCountersByKind()
    {
        proto::FrameDecoder decoder;
        std::vector<uint8_t> stream = bytes({0x03, 0x21, 0x10, 0x00, 0x03, 0x10, 0x11, 0x00});
        std::vector<uint8_t> crcBad = encode(MsgType::Start, 1, {});
        crcBad[1] ^= 0x01;
        stream.insert(stream.end(), crcBad.begin(), crcBad.end());
        const auto unknown = encode(static_cast<MsgType>(0x55), 1, {});
        stream.insert(stream.end(), unknown.begin(), unknown.end());
        stream.insert(stream.end(), 100, 0x42);
        stream.push_back(0);
        QCOMPARE(int(decodeAll(decoder, stream).size()), 5);
        QCOMPARE(decoder.framingErrors(), uint16_t(2));
        QCOMPARE(decoder.crcErrors(), uint16_t(1));
        QCOMPARE(decoder.messageErrors(), uint16_t(1));
        QCOMPARE(decoder.overlongErrors(), uint16_t(1));
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFrameCodec)
#include "tst_framecodec.moc"
