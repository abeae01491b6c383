#include "wallclockpacer.h"

namespace sim {

WallClockPacer::WallClockPacer(double cyclesPerSecond, double speed)
    : m_cyclesPerMs(cyclesPerSecond * speed / 1000.0)
{
}

int WallClockPacer::aheadMs(uint64_t cycle)
{
    const double emulatedMs = static_cast<double>(cycle - m_startCycle) / m_cyclesPerMs;
    const double wallMs =
        std::chrono::duration<double, std::milli>(Clock::now() - m_start).count();
    const double aheadMs = emulatedMs - wallMs;
    if (aheadMs < -kMaxLagMs) {
        m_start = Clock::now();
        m_startCycle = cycle;
        return 0;
    }
    return aheadMs > 0.0 ? static_cast<int>(aheadMs) : 0;
}

} // namespace sim
