#pragma once
// The host side of the firmware's credit-based flow control (PROTOCOL.md "Flow control"):
// every frame sent and not yet answered, with its wire bytes and setpoints. Replies come
// in order, so a reply to frame s also tells that every older frame lost its reply. No Qt.

#include "protocol/protocol.h"

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

namespace spoonbot::link {

struct InFlightFrame
{
    std::uint8_t seq = 0;
    proto::MsgType type = proto::MsgType::Heartbeat;
    std::uint16_t wireBytes = 0;  //!< [bytes]
    std::uint8_t setpoints = 0;   //!< setpoints carried (SETPOINTS only)
    std::uint16_t firstSeq = 0;   //!< first setpoint's sequence number (SETPOINTS only)
    std::uint8_t joint = proto::kNoJoint; //!< the joint a CONFIG configures
    int attempt = 1;              //!< 1 for the first send of a command
    std::int64_t sentMs = 0;      //!< [ms] link clock
};

class InFlightWindow
{
public:
    //! Advertised limits: receive window [bytes] and ring space [setpoints].
    void setWindowBytes(std::uint16_t bytes) { m_windowBytes = bytes; }
    void setFreeSetpoints(std::uint8_t free) { m_freeSetpoints = free; }

    //! True if a frame of `wireBytes` carrying `setpoints` may be sent now.
    bool fits(std::uint16_t wireBytes, std::uint8_t setpoints) const;

    void add(const InFlightFrame &frame);

    //! The reply echoing `seq` answers that frame; older frames lost their replies and
    //! are appended to `lost`. Empty when no frame in flight has that seq.
    std::optional<InFlightFrame> answer(std::uint8_t seq, std::vector<InFlightFrame> &lost);
    //! A reply that names no frame (anonymous NAK of a damaged frame) answers the oldest.
    std::optional<InFlightFrame> answerOldest();
    //! Removes and returns the frames sent before `nowMs - timeoutMs`.
    std::vector<InFlightFrame> expire(std::int64_t nowMs, std::int64_t timeoutMs);

    bool hasSetpointsFrom(std::uint16_t firstSeq) const;
    bool empty() const { return m_frames.empty(); }
    void clear();

    std::uint16_t bytes() const { return m_bytes; }         //!< [bytes] unanswered
    std::uint16_t setpoints() const { return m_setpoints; } //!< unanswered setpoints

private:
    InFlightFrame pop();

    std::deque<InFlightFrame> m_frames;
    std::uint16_t m_windowBytes = 0;
    std::uint8_t m_freeSetpoints = 0;
    std::uint16_t m_bytes = 0;
    std::uint16_t m_setpoints = 0;
};

} // namespace spoonbot::link
