#include "link/setpointstream.h"

#include "link/fixedpoint.h"

#include <algorithm>

namespace spoonbot::link {

SetpointStream::SetpointStream(const std::vector<JointVector> &positionsDeg, std::uint16_t firstSeq)
    : m_firstSeq(firstSeq)
{
    m_cdeg.reserve(positionsDeg.size());
    for (const JointVector &q : positionsDeg) {
        std::array<std::int16_t, kJointCount> wire{};
        for (int j = 0; j < kJointCount; ++j)
            wire[static_cast<std::size_t>(j)] = toCdeg(q[j]);
        m_cdeg.push_back(wire);
    }
}

std::optional<std::size_t> SetpointStream::indexOf(std::uint16_t seq) const
{
    const auto offset = static_cast<std::uint16_t>(seq - m_firstSeq);
    if (offset > size())
        return std::nullopt;
    return offset;
}

std::uint16_t SetpointStream::seqOf(std::size_t index) const
{
    return static_cast<std::uint16_t>(m_firstSeq + index);
}

proto::Setpoints SetpointStream::nextBatch(std::uint8_t maxCount) const
{
    proto::Setpoints batch;
    batch.firstSeq = seqOf(m_sent);
    const std::size_t count =
        std::min<std::size_t>({maxCount, proto::kMaxSetpointsPerFrame, size() - std::min(m_sent, size())});
    batch.count = static_cast<std::uint8_t>(count);
    for (std::size_t k = 0; k < count; ++k)
        std::copy(m_cdeg[m_sent + k].begin(), m_cdeg[m_sent + k].end(), batch.angleCdeg[k]);
    return batch;
}

void SetpointStream::rewindTo(std::uint16_t seq)
{
    if (const auto index = indexOf(seq))
        m_sent = *index;
}

void SetpointStream::acknowledge(std::uint16_t nextSeq)
{
    if (const auto index = indexOf(nextSeq)) {
        m_acked = std::max(m_acked, *index);
        m_sent = std::max(m_sent, m_acked);
    }
}

} // namespace spoonbot::link
