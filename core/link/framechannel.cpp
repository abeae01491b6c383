#include "link/framechannel.h"

#include "link/commandgoal.h"
#include "protocol/frameencoder.h"
#include "protocol/messages.h"

#include <algorithm>

namespace spoonbot::link {

void FrameChannel::open(Transport *transport)
{
    m_transport = transport;
    m_decoder = proto::FrameDecoder();
    m_window.clear();
    m_counters = LinkCounters{};
    m_peakInFlightBytes = m_unexpectedFrames = 0;
    m_lastSentMs = m_lastHeardMs = nowMs();
}

void FrameChannel::resynchronise()
{
    if (m_transport)
        m_transport->write(QByteArray(1, static_cast<char>(proto::kDelimiter)));
}

void FrameChannel::close()
{
    m_transport = nullptr;
    m_window.clear();
}

QByteArray FrameChannel::encode(proto::MsgType type, const std::uint8_t *body, std::uint8_t length) const
{
    std::uint8_t wire[proto::kMaxWireFrameBytes];
    const std::uint16_t wireBytes = proto::encodeFrame(type, m_txSeq, body, length, wire, sizeof wire);
    return QByteArray(reinterpret_cast<const char *>(wire), wireBytes);
}

void FrameChannel::send(proto::MsgType type, const QByteArray &wire, InFlightFrame record)
{
    if (!m_transport)
        return;
    record.seq = m_txSeq++;
    record.type = type;
    record.wireBytes = static_cast<std::uint16_t>(wire.size());
    record.sentMs = m_lastSentMs = nowMs();
    m_window.add(record);
    m_peakInFlightBytes = std::max<int>(m_peakInFlightBytes, m_window.bytes());
    m_transport->write(wire);
}

void FrameChannel::send(proto::MsgType type, const std::uint8_t *body, std::uint8_t length, InFlightFrame record)
{
    send(type, encode(type, body, length), record);
}

void FrameChannel::sendCommand(proto::MsgType type, int attempt)
{
    if (!m_transport)
        return;
    // Heartbeats matter only when nothing else is in flight; they never overrun the window.
    if (type == proto::MsgType::Heartbeat && !m_window.fits(proto::maxWireBytes(0), 0))
        return;
    if (goalOf(type))
        m_newestStateCommand = type;
    InFlightFrame record;
    record.attempt = attempt;
    send(type, nullptr, 0, record);
}

void FrameChannel::receive(const QByteArray &bytes, const std::function<void(const proto::Frame &)> &onFrame)
{
    for (const char byte : bytes) {
        if (!m_transport)
            break; // a frame closed the link
        if (m_decoder.feed(static_cast<std::uint8_t>(byte)) == proto::FrameDecoder::Result::FrameReady) {
            m_lastHeardMs = nowMs();
            onFrame(m_decoder.frame());
        }
    }
    m_counters.rxCrcErrors = m_decoder.crcErrors();
    m_counters.rxFramingErrors = m_decoder.framingErrors() + m_decoder.overlongErrors();
    m_counters.rxMessageErrors = m_decoder.messageErrors() + m_unexpectedFrames;
}

std::optional<InFlightFrame> FrameChannel::answer(std::uint8_t seq, std::vector<InFlightFrame> &lost)
{
    return m_window.answer(seq, lost);
}

std::optional<Reply> FrameChannel::reply(const proto::Frame &frame, std::vector<InFlightFrame> &lost)
{
    Reply reply;
    std::uint8_t free = 0;
    if (frame.type == static_cast<std::uint8_t>(proto::MsgType::Ack)) {
        proto::Ack ack;
        if (!ack.unpack(frame.body, frame.bodyLength))
            return std::nullopt;
        reply.firmware = ack.state;
        reply.nextSeq = ack.nextSeq;
        free = ack.freeSetpoints;
        reply.answered = m_window.answer(frame.seq, lost);
    } else {
        proto::Nak nak;
        if (!nak.unpack(frame.body, frame.bodyLength))
            return std::nullopt;
        ++m_counters.naks;
        reply.firmware = nak.state;
        reply.error = nak.error;
        reply.nextSeq = nak.nextSeq;
        free = nak.freeSetpoints;
        if (nak.rejectedType == 0) {
            // A damaged frame is NAKed anonymously; replies come in order, so it is the
            // oldest one in flight, and it is as good as lost.
            if (const auto damaged = m_window.answerOldest())
                lost.push_back(*damaged);
        } else {
            reply.answered = m_window.answer(frame.seq, lost);
        }
    }
    m_window.setFreeSetpoints(free);
    m_counters.replyTimeouts += static_cast<int>(lost.size());
    return reply;
}

std::vector<InFlightFrame> FrameChannel::expire()
{
    std::vector<InFlightFrame> lost = m_window.expire(nowMs(), proto::kReplyTimeoutMs);
    m_counters.replyTimeouts += static_cast<int>(lost.size());
    return lost;
}

} // namespace spoonbot::link
