// The link's frame layer on its own: sequence numbers, the in-flight window, matching
// ACK/NAK to what they answer, lost replies, heartbeats that never overrun the window.

#include "common/testmain.h"

#include "link/framechannel.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"


using namespace spoonbot;
using namespace spoonbot::link;

namespace {

//! Keeps every write; never answers.
class RecordingTransport : public Transport
{
public:
    bool open(TransportFailure &, QString &) override { return true; }
    void close() override {}
    bool isOpen() const override { return true; }
    void write(const QByteArray &bytes) override { written += bytes; }

    //! The frames written so far, decoded as the firmware would.
    std::vector<std::pair<proto::MsgType, std::uint8_t>> frames() const
    {
        std::vector<std::pair<proto::MsgType, std::uint8_t>> out;
        proto::FrameDecoder decoder;
        for (const char byte : written)
            if (decoder.feed(static_cast<std::uint8_t>(byte)) == proto::FrameDecoder::Result::FrameReady)
                out.emplace_back(static_cast<proto::MsgType>(decoder.frame().type), decoder.frame().seq);
        return out;
    }

    QByteArray written;
};

template <typename Message>
QByteArray wireOf(const Message &message, std::uint8_t seq)
{
    std::uint8_t wire[proto::kMaxWireFrameBytes];
    const std::uint16_t n = proto::encodeMessage(message, seq, wire, sizeof wire);
    return QByteArray(reinterpret_cast<const char *>(wire), n);
}

proto::Ack ackOf(proto::MsgType type, std::uint8_t free)
{
    proto::Ack ack;
    ack.ackedType = static_cast<std::uint8_t>(type);
    ack.freeSetpoints = free;
    return ack;
}

struct Bench
{
    Bench() : channel([this] { return nowMs; }) { channel.open(&transport); }

    //! Feeds `wire` and answers every frame it holds as the link would.
    std::vector<Reply> receive(const QByteArray &wire, std::vector<InFlightFrame> &lost)
    {
        std::vector<Reply> replies;
        channel.receive(wire, [&](const proto::Frame &frame) {
            if (const auto reply = channel.reply(frame, lost))
                replies.push_back(*reply);
            else
                channel.countUnexpected();
        });
        return replies;
    }

    qint64 nowMs = 1000;
    RecordingTransport transport;
    FrameChannel channel;
};

} // namespace

class TestFrameChannel : public QObject
{
    Q_OBJECT

private slots:
    void opensSilentlyAndNumbersFramesInOrder()
    {
        Bench b;
        QCOMPARE(b.transport.written, QByteArray()); // a byte would hold the bootloader
        b.channel.resynchronise();
        QCOMPARE(b.transport.written, QByteArray(1, '\0'));
        b.channel.sendCommand(proto::MsgType::Stop);
        b.channel.sendCommand(proto::MsgType::Clear);
        b.channel.send(proto::MsgType::HelloRequest, nullptr, 0, InFlightFrame{});
        const auto frames = b.transport.frames();
        QCOMPARE(frames.size(), std::size_t(3));
        QCOMPARE(frames[0], std::make_pair(proto::MsgType::Stop, std::uint8_t(0)));
        QCOMPARE(frames[1], std::make_pair(proto::MsgType::Clear, std::uint8_t(1)));
        QCOMPARE(frames[2], std::make_pair(proto::MsgType::HelloRequest, std::uint8_t(2)));
        QCOMPARE(int(b.channel.window().bytes()), b.transport.written.size() - 1);
        QCOMPARE(b.channel.peakInFlightBytes(), b.transport.written.size() - 1);
    }

    void anAckAnswersItsFrameAndLosesTheOlderOnes()
    {
        Bench b;
        b.channel.window().setWindowBytes(255);
        b.channel.sendCommand(proto::MsgType::Stop);
        b.channel.sendCommand(proto::MsgType::Clear);
        b.channel.sendCommand(proto::MsgType::Start);
        std::vector<InFlightFrame> lost;
        const auto replies = b.receive(wireOf(ackOf(proto::MsgType::Start, 17), 2), lost);
        QCOMPARE(replies.size(), std::size_t(1));
        QVERIFY(replies[0].answered);
        QCOMPARE(int(replies[0].answered->seq), 2);
        QCOMPARE(replies[0].answered->type, proto::MsgType::Start);
        QCOMPARE(lost.size(), std::size_t(2));
        QCOMPARE(int(lost[0].seq), 0);
        QCOMPARE(int(lost[1].seq), 1);
        QCOMPARE(b.channel.counters().replyTimeouts, 2);
        QVERIFY(b.channel.window().empty());
        QVERIFY(b.channel.window().fits(10, 17));
        QVERIFY(!b.channel.window().fits(10, 18));
    }

    void anAnonymousNakLosesTheOldestFrame()
    {
        Bench b;
        b.channel.sendCommand(proto::MsgType::Stop);
        b.channel.sendCommand(proto::MsgType::Clear);
        proto::Nak nak;
        nak.error = proto::Code::FrameCrc;
        std::vector<InFlightFrame> lost;
        const auto replies = b.receive(wireOf(nak, 0), lost);
        QCOMPARE(replies.size(), std::size_t(1));
        QVERIFY(!replies[0].answered);
        QCOMPARE(replies[0].error, proto::Code::FrameCrc);
        QCOMPARE(lost.size(), std::size_t(1));
        QCOMPARE(lost[0].type, proto::MsgType::Stop);
        QCOMPARE(b.channel.counters().naks, 1);
        QCOMPARE(b.channel.counters().replyTimeouts, 1);
    }

    void framesWithoutAReplyExpireAfterTheReplyTimeout()
    {
        Bench b;
        b.channel.sendCommand(proto::MsgType::Stop);
        b.nowMs += proto::kReplyTimeoutMs - 1;
        QVERIFY(b.channel.expire().empty());
        b.nowMs += 1;
        const auto expired = b.channel.expire();
        QCOMPARE(expired.size(), std::size_t(1));
        QCOMPARE(expired[0].type, proto::MsgType::Stop);
        QCOMPARE(b.channel.counters().replyTimeouts, 1);
    }

    void heartbeatsNeverOverrunTheWindow()
    {
        Bench b;
        b.channel.window().setWindowBytes(static_cast<std::uint16_t>(proto::maxWireBytes(0)));
        b.channel.sendCommand(proto::MsgType::Heartbeat);
        b.channel.sendCommand(proto::MsgType::Heartbeat); // no room: withheld
        b.channel.sendCommand(proto::MsgType::Stop);      // STOP never waits for credit
        const auto frames = b.transport.frames();
        QCOMPARE(frames.size(), std::size_t(2));
        QCOMPARE(frames[1].first, proto::MsgType::Stop);
    }

    void onlyTheNewestStateCommandIsCurrent()
    {
        Bench b;
        b.channel.sendCommand(proto::MsgType::Stop);
        QVERIFY(b.channel.isNewestStateCommand(proto::MsgType::Stop));
        b.channel.sendCommand(proto::MsgType::Clear);
        b.channel.sendCommand(proto::MsgType::Heartbeat); // sets no state
        QVERIFY(!b.channel.isNewestStateCommand(proto::MsgType::Stop));
        QVERIFY(b.channel.isNewestStateCommand(proto::MsgType::Clear));
    }

    void countsDamagedAndUnexpectedFramesAndWhenItLastHeard()
    {
        Bench b;
        QByteArray wire = wireOf(ackOf(proto::MsgType::Heartbeat, 0), 9);
        QByteArray damaged = wire;
        damaged[2] = static_cast<char>(damaged[2] ^ 0x40);
        proto::Config wrongDirection;
        b.nowMs = 1234;
        std::vector<InFlightFrame> lost;
        b.receive(damaged + wireOf(wrongDirection, 3), lost);
        QCOMPARE(b.channel.counters().rxCrcErrors, 1);
        QCOMPARE(b.channel.counters().rxMessageErrors, 1);
        QCOMPARE(b.channel.lastHeardMs(), qint64(1234));
        b.nowMs = 2000;
        b.receive(damaged, lost);
        QCOMPARE(b.channel.lastHeardMs(), qint64(1234)); // a damaged frame is not heard
    }

    void closingForgetsWhatIsInFlightAndSendsNothing()
    {
        Bench b;
        b.channel.sendCommand(proto::MsgType::Stop);
        b.channel.close();
        QVERIFY(!b.channel.isOpen());
        QVERIFY(b.channel.window().empty());
        const int before = b.transport.written.size();
        b.channel.sendCommand(proto::MsgType::Clear);
        QCOMPARE(b.transport.written.size(), before);
    }
};

SPOONBOT_TEST_MAIN_CORE(TestFrameChannel)
#include "tst_framechannel.moc"
