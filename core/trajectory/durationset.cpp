#include "trajectory/durationset.h"

#include "trajectory/bracketedroot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spoonbot {

namespace {

//! Up to two crossings per smooth piece (travel falls, then rises), one on the cruise line.
constexpr int kMaxBreaks = 1 + 2 * (2 * ExtremalPath::kPieces + 1);
//! Step of the one-sided slope at a piece end, as a fraction of the piece's parameter range.
constexpr double kSlopeStep = 1e-7;

struct Breaks
{
    std::array<double, kMaxBreaks> t{};
    int count = 0;
    void add(double x)
    {
        if (count < kMaxBreaks)
            t[static_cast<std::size_t>(count++)] = x;
    }
};

//! Every T where the path's travel equals distanceDeg. Within a smooth piece the travel has
//! at most one turning point (it falls while a longer profile spends more time below the
//! goal velocity, then rises): when the slopes at the ends differ in sign the turning point
//! splits the piece into two monotone stretches, each with at most one crossing, refined to
//! rounding in the piece's own parameter. The cruise line's crossing is closed-form.
void addCrossings(const ExtremalPath &path, double distanceDeg, Breaks &out)
{
    for (int k = 0; k < ExtremalPath::kPieces; ++k) {
        const double begin = path.pieceBegin(k);
        const double end = path.pieceEnd(k);
        if (!(end > begin))
            continue;
        const auto g = [&](double x) { return path.pointOf(k, x).distanceDeg - distanceDeg; };
        const double step = kSlopeStep * (end - begin);
        const double gBegin = g(begin);
        const double gEnd = g(end);
        const double slopeBegin = g(begin + step) - gBegin;
        const double slopeEnd = gEnd - g(end - step);
        const auto crossing = [&](double x0, double x1, double g0, double g1) {
            if ((g0 < 0.0) != (g1 < 0.0))
                out.add(path.pointOf(k, bracketedRoot(g, x0, x1, g0, g1)).durationS);
        };
        if ((slopeBegin < 0.0) == (slopeEnd < 0.0)) {
            crossing(begin, end, gBegin, gEnd);
            continue;
        }
        const auto slope = [&](double x) { return g(x + step) - g(x - step); };
        const double turn = bracketedRoot(slope, begin, end, slopeBegin, slopeEnd);
        const double gTurn = g(turn);
        crossing(begin, turn, gBegin, gTurn);
        crossing(turn, end, gTurn, gEnd);
    }
    const ExtremalPath::Point c = path.cruiseStart();
    const double tLine = c.durationS - (c.distanceDeg - distanceDeg) / path.cruiseVelocityDegS();
    if (tLine > c.durationS)
        out.add(tLine);
}

} // namespace

DurationSet::DurationSet(const ExtremalPath &farthest, const ExtremalPath &least, double distanceDeg)
{
    Breaks b;
    const double tStart = farthest.minDurationS();
    b.add(tStart);
    addCrossings(farthest, distanceDeg, b);
    addCrossings(least, distanceDeg, b);
    std::sort(b.t.begin(), b.t.begin() + b.count);
    const auto feasible = [&](double t) {
        return least.distanceDeg(t) <= distanceDeg && distanceDeg <= farthest.distanceDeg(t);
    };
    const double inf = std::numeric_limits<double>::infinity();
    // Between neighbouring breaks feasibility cannot change; the last stretch is always
    // feasible (the travel bounds run off to +-inf).
    for (int i = 0; i < b.count; ++i) {
        const double begin = b.t[static_cast<std::size_t>(i)];
        const bool last = i + 1 == b.count;
        const double end = last ? inf : b.t[static_cast<std::size_t>(i) + 1];
        if (!last && !(end > begin))
            continue;
        if (!last && !feasible(begin + (end - begin) / 2.0))
            continue;
        if (m_count > 0 && m_hi[static_cast<std::size_t>(m_count) - 1] >= begin) {
            m_hi[static_cast<std::size_t>(m_count) - 1] = end; // continues the previous interval
        } else if (m_count < kMaxIntervals) {
            m_lo[static_cast<std::size_t>(m_count)] = begin;
            m_hi[static_cast<std::size_t>(m_count)] = end;
            ++m_count;
        }
    }
}

double DurationSet::earliestFrom(double tS) const
{
    for (int i = 0; i < m_count; ++i) {
        if (tS <= m_hi[static_cast<std::size_t>(i)])
            return std::max(tS, m_lo[static_cast<std::size_t>(i)]);
    }
    return tS;
}

} // namespace spoonbot
