#pragma once
// Keeps emulated time in step with the wall clock: simavr runs a busy firmware several
// times faster than a real 16 MHz part, which would make every timing test meaningless.

#include <chrono>
#include <cstdint>

namespace sim {

class WallClockPacer
{
public:
    //! `cyclesPerSecond`: emulated clock [Hz]; `speed`: emulated seconds per wall second.
    WallClockPacer(double cyclesPerSecond, double speed);

    //! How long the caller may wait for host input before emulation must go on [ms];
    //! 0 when emulation is behind. Emulation that falls more than kMaxLagMs behind (a
    //! busy machine) drops the lag instead of running in a burst to catch up, so the
    //! firmware never sees a compressed stretch of host traffic.
    int aheadMs(uint64_t cycle);

private:
    static constexpr double kMaxLagMs = 20.0;

    using Clock = std::chrono::steady_clock;
    double m_cyclesPerMs = 16000.0; //!< [cycles/ms] emulated cycles per wall millisecond
    Clock::time_point m_start = Clock::now();
    uint64_t m_startCycle = 0;
};

} // namespace sim
