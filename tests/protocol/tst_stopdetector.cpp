// The receive interrupt's STOP recogniser against the full decoder: it fires on the
// delimiter of every valid STOP frame, whatever its seq and escapes, and never on
// anything the decoder would not decode as a STOP.

#include "common/testmain.h"
#include "protocoltestutil.h"
#include "protocol/stopdetector.h"

#include <QtTest/QTest>

#include <random>

using namespace spoonbot::test;
using proto::MsgType;

namespace {

//! Indexes of the bytes on which `detector` fired.
std::vector<size_t> firings(proto::StopDetector &detector, const std::vector<uint8_t> &stream)
{
    std::vector<size_t> at;
    for (size_t i = 0; i < stream.size(); ++i)
        if (detector.feed(stream[i]))
            at.push_back(i);
    return at;
}

//! Indexes of the delimiters that end a frame the full decoder reads as a STOP.
std::vector<size_t> decodedStops(const std::vector<uint8_t> &stream)
{
    proto::FrameDecoder decoder;
    std::vector<size_t> at;
    for (size_t i = 0; i < stream.size(); ++i) {
        if (decoder.feed(stream[i]) == proto::FrameDecoder::Result::FrameReady
            && decoder.frame().type == uint8_t(MsgType::Stop) && decoder.frame().bodyLength == 0)
            at.push_back(i);
    }
    return at;
}

} // namespace

class TestStopDetector : public QObject
{
    Q_OBJECT

private slots:
    void firesOnTheDelimiterOfEveryStop()
    {
        // Every seq, so every CRC: zeros (COBS codes) and 0x21/0x7D (escapes) among them.
        for (int seq = 0; seq < 256; ++seq) {
            proto::StopDetector detector;
            const auto wire = encode(MsgType::Stop, uint8_t(seq), {});
            const auto fired = firings(detector, wire);
            QCOMPARE(fired.size(), size_t(1));
            QCOMPARE(fired[0], wire.size() - 1);
        }
    }

    void ignoresOtherFrames_data()
    {
        QTest::addColumn<int>("type");
        QTest::addColumn<QByteArray>("body");
        QTest::newRow("clear") << int(MsgType::Clear) << QByteArray();
        QTest::newRow("heartbeat") << int(MsgType::Heartbeat) << QByteArray();
        QTest::newRow("stop with a body") << int(MsgType::Stop) << QByteArray(1, '\0');
        QTest::newRow("setpoints") << int(MsgType::Setpoints) << QByteArray(13, '\x16');
    }

    void ignoresOtherFrames()
    {
        QFETCH(int, type);
        QFETCH(QByteArray, body);
        for (int seq = 0; seq < 256; ++seq) {
            proto::StopDetector detector;
            const std::vector<uint8_t> bodyBytes(body.begin(), body.end());
            QVERIFY(firings(detector, encode(MsgType(type), uint8_t(seq), bodyBytes)).empty());
        }
    }

    void agreesWithTheDecoderOnDamagedStreams()
    {
        // Random traffic with STOPs among other frames, then bytes flipped, dropped or
        // inserted: the recogniser fires exactly where the decoder finds a STOP.
        std::mt19937 rng(propertySeed());
        const MsgType types[] = {MsgType::Stop, MsgType::Clear, MsgType::Heartbeat, MsgType::Start,
                                 MsgType::Setpoints};
        int stops = 0;
        for (int c = 0; c < propertyCases(); ++c) {
            std::vector<uint8_t> stream;
            for (int f = 0; f < 12; ++f) {
                const MsgType type = types[rng() % 5];
                std::vector<uint8_t> body;
                if (type == MsgType::Setpoints)
                    for (int i = 0; i < 13; ++i)
                        body.push_back(uint8_t(rng()));
                const auto wire = encode(type, uint8_t(rng()), body);
                stream.insert(stream.end(), wire.begin(), wire.end());
            }
            for (int damage = int(rng() % 4); damage > 0; --damage) {
                const size_t at = rng() % stream.size();
                switch (rng() % 3) {
                case 0: stream[at] = uint8_t(rng()); break;
                case 1: stream.erase(stream.begin() + long(at)); break;
                default: stream.insert(stream.begin() + long(at), uint8_t(rng())); break;
                }
            }
            proto::StopDetector detector;
            const auto expected = decodedStops(stream);
            QCOMPARE(firings(detector, stream), expected);
            stops += int(expected.size());
        }
        QVERIFY(stops > propertyCases()); // the streams did hold STOPs
    }
};

SPOONBOT_TEST_MAIN_CORE(TestStopDetector)
#include "tst_stopdetector.moc"
