#pragma once
// When the emulated firmware last emitted a new pulse width. The emulator now and then times
// one pulse a timer tick (0.5 us) off the width the firmware set (seen: one frame of
// 1404.5 us on a joint commanded 1404.0 us before and after STOP), so a change of one tick
// is not a new width; the test motions move every joint by at least 2 us per frame.

#include <array>
#include <cmath>

namespace spoonbot::test {

class PulseChanges
{
public:
    static constexpr double kTimerTickUs = 0.5; //!< [us]

    //! A harness report: from tUs [us, emulated] on, `joint` pulses pulseUs [us].
    void add(double tUs, int joint, double pulseUs)
    {
        double &before = m_pulseUs[static_cast<std::size_t>(joint) % m_pulseUs.size()];
        if (before < 0.0 || std::abs(pulseUs - before) > kTimerTickUs)
            m_lastUs = tUs;
        before = pulseUs;
    }

    //! Start of the last frame with a new width on any joint [us], -1 before any.
    double lastUs() const { return m_lastUs; }
    //! The width `joint` pulses now [us], -1 before any report.
    double pulseUs(int joint) const { return m_pulseUs[static_cast<std::size_t>(joint) % m_pulseUs.size()]; }

private:
    std::array<double, 5> m_pulseUs{{-1.0, -1.0, -1.0, -1.0, -1.0}};
    double m_lastUs = -1.0;
};

} // namespace spoonbot::test
