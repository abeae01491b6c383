#pragma once
// A plan's setpoints on their way to the firmware: fixed-point values, sequence numbers
// (u16, wrapping), the next one to send and what the firmware acknowledged and played.
// No Qt.

#include "common/types.h"
#include "protocol/messages.h"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace spoonbot::link {

class SetpointStream
{
public:
    SetpointStream() = default;
    //! Setpoints `positionsDeg` (every one fits the wire) numbered from `firstSeq`.
    SetpointStream(const std::vector<JointVector> &positionsDeg, std::uint16_t firstSeq);

    std::size_t size() const { return m_cdeg.size(); }
    std::uint16_t firstSeq() const { return m_firstSeq; }
    //! Sequence number after the last setpoint.
    std::uint16_t endSeq() const { return seqOf(size()); }

    //! Index of sequence number `seq` in 0..size(), or empty outside the plan.
    std::optional<std::size_t> indexOf(std::uint16_t seq) const;
    std::uint16_t seqOf(std::size_t index) const;

    //! The next batch of at most `maxCount` unsent setpoints; count 0 when all were sent.
    proto::Setpoints nextBatch(std::uint8_t maxCount) const;
    //! Marks the batch as sent.
    void advance(std::uint8_t count) { m_sent += count; }
    //! Sends again from `seq` (a lost frame or a NAK naming the firmware's nextSeq).
    void rewindTo(std::uint16_t seq);

    //! The firmware expects `nextSeq`: everything before it is buffered or played.
    void acknowledge(std::uint16_t nextSeq);
    std::size_t sent() const { return m_sent; }
    std::size_t acknowledged() const { return m_acked; }
    bool allSent() const { return m_sent >= size(); }

    //! The wire value of setpoint `index` [0.01 deg].
    const std::array<std::int16_t, kJointCount> &cdeg(std::size_t index) const { return m_cdeg[index]; }

private:
    std::vector<std::array<std::int16_t, kJointCount>> m_cdeg;
    std::uint16_t m_firstSeq = 0;
    std::size_t m_sent = 0;  //!< setpoints sent (or resent) so far, from the start
    std::size_t m_acked = 0; //!< setpoints the firmware has buffered
};

} // namespace spoonbot::link
