#pragma once
// The frame layer of the robot link (PROTOCOL.md "Framing", "Flow control"): numbers and
// encodes every frame once, keeps it in the in-flight window until its reply, matches ACK
// and NAK to the frame they answer and names the frames whose replies were lost. It knows
// no plans, models or link states: its owner decides what a lost frame means (resend,
// rewind, give up). No signals; the owner's clock.

#include "link/inflightwindow.h"
#include "link/linktypes.h"
#include "link/transport.h"
#include "protocol/framedecoder.h"

#include <QByteArray>

#include <functional>
#include <optional>
#include <vector>

namespace spoonbot::link {

//! An ACK or NAK in host terms.
struct Reply
{
    proto::State firmware = proto::State::Idle; //!< the firmware's state after the frame
    proto::Code error = proto::Code::Ok;        //!< Ok for an ACK
    std::uint16_t nextSeq = 0;                  //!< the setpoint the firmware expects next
    std::optional<InFlightFrame> answered;      //!< empty: it names no frame in flight
};

class FrameChannel
{
public:
    using Clock = std::function<qint64()>; //!< [ms]

    explicit FrameChannel(Clock nowMs) : m_nowMs(std::move(nowMs)) {}

    //! A new connection over `transport` (not owned): fresh decoder, window and counters.
    //! Sends nothing: a byte while the Mega's bootloader waits after the open's reset
    //! keeps it waiting for a programmer instead of starting the firmware.
    void open(Transport *transport);
    //! A lone delimiter: ends whatever partial frame the board was receiving.
    void resynchronise();
    //! Forgets the transport and everything in flight.
    void close();
    bool isOpen() const { return m_transport != nullptr; }

    //! The wire bytes (COBS + CRC) of the next frame; the one place frames are encoded.
    QByteArray encode(proto::MsgType type, const std::uint8_t *body, std::uint8_t length) const;
    //! Sends wire bytes from encode() and records them in flight.
    void send(proto::MsgType type, const QByteArray &wire, InFlightFrame record);
    void send(proto::MsgType type, const std::uint8_t *body, std::uint8_t length, InFlightFrame record);
    //! A command without a body. Heartbeats go only when the window has room for them.
    void sendCommand(proto::MsgType type, int attempt = 1);
    //! True if `type` is the newest state-setting command sent: only that one is resent
    //! when lost, so a late STOP can never follow its CLEAR.
    bool isNewestStateCommand(proto::MsgType type) const { return type == m_newestStateCommand; }

    //! Decodes `bytes` and calls `onFrame` for each frame; stops if the channel closes.
    void receive(const QByteArray &bytes, const std::function<void(const proto::Frame &)> &onFrame);
    //! The frame in flight numbered `seq` answered; older ones lost their replies (`lost`).
    std::optional<InFlightFrame> answer(std::uint8_t seq, std::vector<InFlightFrame> &lost);
    //! An ACK or NAK; empty if its body is malformed. Frames it shows lost go to `lost`,
    //! counted as reply timeouts. An anonymous NAK (a damaged frame) loses the oldest.
    std::optional<Reply> reply(const proto::Frame &frame, std::vector<InFlightFrame> &lost);
    //! Frames unanswered for the protocol's reply timeout, counted as reply timeouts.
    std::vector<InFlightFrame> expire();
    //! A valid frame of a type the firmware never sends (counted as a message error).
    void countUnexpected() { ++m_unexpectedFrames; }

    InFlightWindow &window() { return m_window; }
    const InFlightWindow &window() const { return m_window; }
    LinkCounters &counters() { return m_counters; }
    const LinkCounters &counters() const { return m_counters; }
    qint64 nowMs() const { return m_nowMs(); }
    qint64 lastSentMs() const { return m_lastSentMs; }   //!< [ms]
    qint64 lastHeardMs() const { return m_lastHeardMs; } //!< [ms] last valid frame
    int peakInFlightBytes() const { return m_peakInFlightBytes; } //!< [bytes]

private:
    Clock m_nowMs;
    Transport *m_transport = nullptr;
    proto::FrameDecoder m_decoder;
    InFlightWindow m_window;
    LinkCounters m_counters;
    std::uint8_t m_txSeq = 0;
    proto::MsgType m_newestStateCommand = proto::MsgType::Heartbeat;
    qint64 m_lastSentMs = 0;
    qint64 m_lastHeardMs = 0;
    int m_peakInFlightBytes = 0;
    int m_unexpectedFrames = 0;
};

} // namespace spoonbot::link
