// FeedingSession at the mouth: wait for Done, wait N s, or wait N s unless Done, plus extra
// time. A timed wait runs on the firmware's clock (the uptime of every STATUS, 100 ms
// apart), so it means the same on the real arm, the real-time simulator and a stepped test.

#include "session/feedingsession.h"

#include <algorithm>
#include <cmath>

namespace spoonbot::session {

bool FeedingSession::doneAllowed() const
{
    return m_state == SessionState::WaitingForDone && (!m_waitEndMs || (m_profile && m_profile->doneEndsWait));
}

void FeedingSession::done()
{
    if (doneAllowed())
        retreat();
}

std::optional<double> FeedingSession::mouthWaitLeftS() const
{
    if (!m_waitEndMs)
        return std::nullopt;
    const std::int64_t leftMs = std::int64_t(*m_waitEndMs) - std::int64_t(m_link.lastTelemetry().uptimeMs);
    return static_cast<double>(std::max<std::int64_t>(0, leftMs)) / 1000.0;
}

bool FeedingSession::extendMouthWait(double seconds)
{
    if (!m_waitEndMs || !(seconds > 0.0))
        return false;
    *m_waitEndMs += static_cast<std::uint32_t>(std::lround(seconds * 1000.0));
    emit mouthWaitTicked(*mouthWaitLeftS());
    return true;
}

void FeedingSession::onWaitTelemetry(const link::Telemetry &telemetry)
{
    if (!m_waitEndMs || m_state != SessionState::WaitingForDone)
        return;
    if (telemetry.uptimeMs >= *m_waitEndMs)
        retreat();
    else
        emit mouthWaitTicked(*mouthWaitLeftS());
}

} // namespace spoonbot::session
