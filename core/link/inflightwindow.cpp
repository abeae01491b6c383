#include "link/inflightwindow.h"

#include <algorithm>

namespace spoonbot::link {

bool InFlightWindow::fits(std::uint16_t wireBytes, std::uint8_t setpoints) const
{
    return m_bytes + wireBytes <= m_windowBytes && m_setpoints + setpoints <= m_freeSetpoints;
}

void InFlightWindow::add(const InFlightFrame &frame)
{
    m_frames.push_back(frame);
    m_bytes = static_cast<std::uint16_t>(m_bytes + frame.wireBytes);
    m_setpoints = static_cast<std::uint16_t>(m_setpoints + frame.setpoints);
}

InFlightFrame InFlightWindow::pop()
{
    const InFlightFrame frame = m_frames.front();
    m_frames.pop_front();
    m_bytes = static_cast<std::uint16_t>(m_bytes - frame.wireBytes);
    m_setpoints = static_cast<std::uint16_t>(m_setpoints - frame.setpoints);
    return frame;
}

std::optional<InFlightFrame> InFlightWindow::answer(std::uint8_t seq, std::vector<InFlightFrame> &lost)
{
    const auto match = std::find_if(m_frames.begin(), m_frames.end(),
                                    [seq](const InFlightFrame &f) { return f.seq == seq; });
    if (match == m_frames.end())
        return std::nullopt;
    while (m_frames.front().seq != seq)
        lost.push_back(pop());
    return pop();
}

std::optional<InFlightFrame> InFlightWindow::answerOldest()
{
    if (m_frames.empty())
        return std::nullopt;
    return pop();
}

std::vector<InFlightFrame> InFlightWindow::expire(std::int64_t nowMs, std::int64_t timeoutMs)
{
    std::vector<InFlightFrame> expired;
    while (!m_frames.empty() && nowMs - m_frames.front().sentMs >= timeoutMs)
        expired.push_back(pop());
    return expired;
}

bool InFlightWindow::hasSetpointsFrom(std::uint16_t firstSeq) const
{
    return std::any_of(m_frames.begin(), m_frames.end(), [firstSeq](const InFlightFrame &f) {
        return f.type == proto::MsgType::Setpoints && f.firstSeq == firstSeq;
    });
}

void InFlightWindow::clear()
{
    m_frames.clear();
    m_bytes = 0;
    m_setpoints = 0;
}

} // namespace spoonbot::link
