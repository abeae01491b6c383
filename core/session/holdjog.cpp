#include "session/holdjog.h"

#include <QElapsedTimer>

#include <memory>
#include <utility>

namespace spoonbot::session {

HoldJog::HoldJog(Hooks hooks, std::function<qint64()> nowMs, QObject *parent)
    : QObject(parent)
    , m_hooks(std::move(hooks))
    , m_clock(std::move(nowMs))
    , m_ownTimer(!m_clock)
{
    if (m_ownTimer) {
        auto steady = std::make_shared<QElapsedTimer>();
        steady->start();
        m_clock = [steady] { return steady->elapsed(); };
        m_timer.setInterval(kHoldTickMs);
        connect(&m_timer, &QTimer::timeout, this, &HoldJog::tick);
    }
}

void HoldJog::press()
{
    m_holding = true;
    m_refreshedMs = m_clock();
    if (m_ownTimer)
        m_timer.start();
    if (!m_hooks.step())
        end(false);
}

void HoldJog::refresh()
{
    if (m_holding)
        m_refreshedMs = m_clock();
}

void HoldJog::release()
{
    if (m_holding)
        end(false);
}

void HoldJog::tick()
{
    if (!m_holding)
        return;
    if (m_clock() - m_refreshedMs > kHoldDeadmanMs) {
        end(true);
        return;
    }
    if (m_hooks.readyForStep() && !m_hooks.step())
        end(false);
}

void HoldJog::end(bool lost)
{
    m_holding = false;
    m_timer.stop();
    m_hooks.dropQueued();
    emit holdEnded(lost);
}

} // namespace spoonbot::session
