#include "view3d/playbackclock.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

PlaybackClock::PlaybackClock(QObject *parent)
    : QObject(parent)
{
    m_timer.setInterval(kTickMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &PlaybackClock::tick);
}

void PlaybackClock::setDuration(double durationS)
{
    pause();
    m_durationS = std::isfinite(durationS) ? std::max(0.0, durationS) : 0.0;
    m_timeS = -1.0; // forces the signal: the new plan must be shown at 0 s
    seek(0.0);
}

void PlaybackClock::seek(double tS)
{
    const double clamped = std::isfinite(tS) ? std::clamp(tS, 0.0, m_durationS) : 0.0;
    if (clamped == m_timeS)
        return;
    m_timeS = clamped;
    emit timeChanged(m_timeS);
}

void PlaybackClock::play()
{
    if (isPlaying() || m_durationS <= 0.0)
        return;
    if (m_timeS >= m_durationS)
        seek(0.0);
    m_wallClock.start();
    m_lastWallS = 0.0;
    m_timer.start();
    emit playingChanged(true);
}

void PlaybackClock::pause()
{
    if (!isPlaying())
        return;
    m_timer.stop();
    emit playingChanged(false);
}

void PlaybackClock::togglePlaying()
{
    if (isPlaying())
        pause();
    else
        play();
}

void PlaybackClock::tick()
{
    // Advance by the wall time really elapsed, so a busy machine drops frames, not speed.
    const double nowS = 1e-9 * static_cast<double>(m_wallClock.nsecsElapsed());
    seek(m_timeS + (nowS - m_lastWallS));
    m_lastWallS = nowS;
    if (m_timeS >= m_durationS)
        pause();
}

} // namespace spoonbot
