#include "session/motion.h"

#include <algorithm>

namespace spoonbot::session {

void Motion::setPlayedS(double executedS)
{
    if (m_outcome != Outcome::Running || m_durationS <= 0.0)
        return;
    m_fraction = std::clamp(executedS / m_durationS, 0.0, 1.0);
    emit progressed(m_fraction);
}

void Motion::end(Outcome outcome, const QString &reason)
{
    if (m_outcome != Outcome::Running || outcome == Outcome::Running)
        return;
    m_outcome = outcome;
    m_reason = reason;
    if (outcome == Outcome::Reached)
        m_fraction = 1.0;
    emit ended(outcome);
}

} // namespace spoonbot::session
