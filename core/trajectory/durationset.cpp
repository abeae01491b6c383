#include "trajectory/durationset.h"

#include "common/polynomial.h"
#include "trajectory/bracketedroot.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spoonbot {

namespace {

constexpr int kDegree = ExtremalPath::kBranchDegree;
using BranchPolynomial = Polynomial<kDegree + 1>;
using BranchRoots = UnitRoots<kDegree + 1>;
//! At most one crossing per monotone stretch of a branch, one on the cruise line.
constexpr int kMaxBreaks = 1 + 2 * (ExtremalPath::kMaxBranches * kDegree + 1);
//! Relative distance [deg / deg, at least 1 deg] within which travel reaches the goal.
constexpr double kDistanceTolerance = 1e-12;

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

//! The polynomial through y[i] at u = i / kDegree (Newton's divided differences).
BranchPolynomial interpolate(std::array<double, kDegree + 1> y)
{
    for (int k = 1; k <= kDegree; ++k)
        for (int i = kDegree; i >= k; --i)
            y[static_cast<std::size_t>(i)] = (y[static_cast<std::size_t>(i)] - y[static_cast<std::size_t>(i) - 1]) * kDegree / k;
    BranchPolynomial p;
    p.degree = kDegree;
    // Horner on the Newton form: p = y0 + (u - u0)(y1 + (u - u1)(y2 + ...)).
    for (int i = kDegree; i >= 0; --i) {
        const double node = static_cast<double>(i) / kDegree;
        for (int k = kDegree; k >= 1; --k)
            p.c[static_cast<std::size_t>(k)] = p.c[static_cast<std::size_t>(k) - 1] - node * p.c[static_cast<std::size_t>(k)];
        p.c[0] = y[static_cast<std::size_t>(i)] - node * p.c[0];
    }
    return p;
}

//! Every turning point of p in (0, 1), from the derivative chain down to a line.
BranchRoots turningPoints(const BranchPolynomial &p)
{
    std::array<BranchPolynomial, kDegree> chain{}; // chain[k] = (k + 1)-th derivative
    chain[0] = p.derivative();
    for (int k = 1; k < kDegree; ++k)
        chain[static_cast<std::size_t>(k)] = chain[static_cast<std::size_t>(k) - 1].derivative();
    BranchRoots roots;
    for (int k = kDegree - 1; k >= 0; --k)
        roots = rootsInUnitInterval(chain[static_cast<std::size_t>(k)], roots);
    return roots;
}

//! Every T where the path's travel equals distanceDeg. Along each branch travel (scaled)
//! is a polynomial in u: interpolated through kDegree + 1 members, its turning points
//! split the branch into monotone stretches, each with at most one crossing, which is then
//! refined to rounding on the true travel. The cruise line's crossing is closed-form.
void addCrossings(const ExtremalPath &path, double distanceDeg, Breaks &out)
{
    for (int b = 0; b < path.branchCount(); ++b) {
        const auto g = [&](double u) { return path.branchPoint(b, u).point.distanceDeg - distanceDeg; };
        std::array<double, kDegree + 1> gNode{};
        std::array<double, kDegree + 1> scaled{};
        for (int i = 0; i <= kDegree; ++i) {
            const ExtremalPath::BranchPoint p = path.branchPoint(b, static_cast<double>(i) / kDegree);
            gNode[static_cast<std::size_t>(i)] = p.point.distanceDeg - distanceDeg;
            scaled[static_cast<std::size_t>(i)] = gNode[static_cast<std::size_t>(i)] * p.polynomialScale;
        }
        const BranchRoots turns = turningPoints(interpolate(scaled));
        double u0 = 0.0;
        double g0 = gNode[0];
        for (int k = 0; k <= turns.count; ++k) {
            const double u1 = k < turns.count ? turns.x[static_cast<std::size_t>(k)] : 1.0;
            const double g1 = k < turns.count ? g(u1) : gNode[kDegree];
            if ((g0 < 0.0) != (g1 < 0.0))
                out.add(path.branchPoint(b, bracketedRoot(g, u0, u1, g0, g1)).point.durationS);
            u0 = u1;
            g0 = g1;
        }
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
    // Travel within rounding of the distance counts as reaching it.
    const double tolerance = kDistanceTolerance * std::max(1.0, std::abs(distanceDeg));
    const auto feasible = [&](double t) {
        return least.distanceDeg(t) <= distanceDeg + tolerance && distanceDeg <= farthest.distanceDeg(t) + tolerance;
    };
    const double inf = std::numeric_limits<double>::infinity();
    // The fastest way to the goal velocity may land on the distance alone, even when every
    // slightly longer motion overshoots it (a start already at full acceleration).
    if (std::abs(farthest.distanceDeg(tStart) - distanceDeg) <= tolerance) {
        m_lo[0] = m_hi[0] = tStart;
        m_count = 1;
    }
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
