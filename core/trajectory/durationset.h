#pragma once
// The durations at which one joint can make its move exactly: the minimum duration, then
// the rest of [minimum, inf) minus the blocked intervals. A duration T works when the goal
// distance lies between the least and the farthest travel in T (ExtremalPath); the set's
// ends are where either of those equals the distance.

#include "trajectory/extremalpath.h"

#include <array>

namespace spoonbot {

class DurationSet
{
public:
    static constexpr int kMaxIntervals = 8;

    //! The set for a joint that must travel distanceDeg between the two extremal families.
    DurationSet(const ExtremalPath &farthest, const ExtremalPath &least, double distanceDeg);

    //! Smallest duration [s].
    double minimumS() const { return m_lo[0]; }
    //! Smallest duration >= t in the set [s].
    double earliestFrom(double tS) const;
    //! Blocked intervals (gaps between feasible intervals): count and ends [s].
    int blockedCount() const { return m_count - 1; }
    double blockedBeginS(int i) const { return m_hi[static_cast<std::size_t>(i)]; }
    double blockedEndS(int i) const { return m_lo[static_cast<std::size_t>(i) + 1]; }

private:
    std::array<double, kMaxIntervals> m_lo{}; //!< feasible interval starts [s]
    std::array<double, kMaxIntervals> m_hi{}; //!< feasible interval ends [s]; the last is inf
    int m_count = 0;
};

} // namespace spoonbot
