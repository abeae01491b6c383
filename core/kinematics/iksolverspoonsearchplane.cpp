// The 1-D search over the redundancy angle lambda in one vertical plane (one joint-1 choice).

#include "kinematics/iksolverspoonsearch.h"

#include "kinematics/bracketsearch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spoonbot {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegenerateMm2 = 1e-9; //!< [mm^2] wrist on the joint-2 axis: lambda is free
constexpr double kRootToleranceRad = 1e-12;
constexpr double kEndNudgeRad = 1e-9;
constexpr int kMaxRootIterations = 60;
constexpr int kMaxIslandIterations = 40; //!< golden steps: a 15 deg bracket down to ~1e-6 deg

struct Interval
{
    double lo = 0.0, hi = 0.0; //!< [rad] of lambda
};

//! Adds the parts of the arc [start, start + len] inside the window [winLo, winLo + winLen].
void intersectArc(double start, double len, double winLo, double winLen, std::array<Interval, 4> &out, int &count)
{
    const double winHi = winLo + winLen;
    const double s = wrapFrom(start, winLo);
    if (s <= winHi && count < 4)
        out[static_cast<std::size_t>(count++)] = {s, std::min(s + len, winHi)};
    if (s - kTwoPi + len >= winLo && count < 4)
        out[static_cast<std::size_t>(count++)] = {winLo, std::min(s - kTwoPi + len, winHi)};
}

} // namespace

void IkSolverSpoonSearch::consider(const PlanarSample &s, double q1Rad, double baseCost, Best &best) const
{
    if (!s.feasible() || (best.found && baseCost + s.cost >= best.cost))
        return;
    best = Best{baseCost + s.cost, q1Rad, s, true};
}

void IkSolverSpoonSearch::searchPlane(const PlanarGoal &goal, double q1Rad, double baseCost, Best &best)
{
    // Joint 5 = phi5 - lambda - offset5 within its limits gives a window for lambda.
    const double winLo = goal.phi5Rad - m_chain.offsetRad[3] - m_chain.maxRad[3];
    const double winLen = m_chain.maxRad[3] - m_chain.minRad[3];

    // Two-link reach: |P4 - a4 e(lambda)| in [|a2 - a3|, a2 + a3] gives up to two arcs.
    const double a2 = m_chain.linkMm[0], a3 = m_chain.linkMm[1], a4 = m_chain.linkMm[2];
    const double dMax = a2 + a3, dMin = std::abs(a2 - a3);
    const double wrist = std::hypot(goal.wristXMm, goal.wristYMm);
    std::array<Interval, 4> intervals;
    int count = 0;
    if (wrist * a4 < kDegenerateMm2) {
        if (a4 >= dMin && a4 <= dMax)
            intersectArc(winLo, kTwoPi, winLo, winLen, intervals, count);
    } else {
        const double gamma = std::atan2(goal.wristYMm, goal.wristXMm);
        const double cLo = (wrist * wrist + a4 * a4 - dMax * dMax) / (2.0 * a4 * wrist);
        const double cHi = (wrist * wrist + a4 * a4 - dMin * dMin) / (2.0 * a4 * wrist);
        const double outer = std::acos(std::clamp(cLo, -1.0, 1.0));
        const double inner = cHi >= 1.0 ? 0.0 : std::acos(std::max(cHi, -1.0));
        if (inner <= 0.0) {
            intersectArc(gamma - outer, 2.0 * outer, winLo, winLen, intervals, count);
        } else if (inner <= outer) {
            intersectArc(gamma + inner, outer - inner, winLo, winLen, intervals, count);
            intersectArc(gamma - outer, outer - inner, winLo, winLen, intervals, count);
        }
    }

    // The seed's own lambda is always tried: from a seed that solves the target, it is the answer.
    const double seedLambda = goal.seedRad[0] + goal.seedRad[1] + goal.seedRad[2] + m_chain.offsetRad[0]
                              + m_chain.offsetRad[1] + m_chain.offsetRad[2];
    for (int n = 0; n < count; ++n) {
        const Interval &iv = intervals[static_cast<std::size_t>(n)];
        const double lambda = wrapFrom(seedLambda, iv.lo);
        if (lambda <= iv.hi) {
            for (const PlanarSample &s : evaluatePlanar(m_chain, goal, lambda))
                consider(s, q1Rad, baseCost, best);
            m_diagnostics.evaluations += 2;
            break;
        }
    }

    const double step = degToRad(kLambdaStepDeg);
    for (int n = 0; n < count; ++n) {
        const Interval &iv = intervals[static_cast<std::size_t>(n)];
        // Ends move inward by kEndNudgeRad: at a reach end the two elbows meet and d cost / d lambda
        // is infinite, its sign unknowable; just inside, it is finite and points the right way.
        const double lo = iv.hi - iv.lo > 4.0 * kEndNudgeRad ? iv.lo + kEndNudgeRad : 0.5 * (iv.lo + iv.hi);
        const double hi = iv.hi - iv.lo > 4.0 * kEndNudgeRad ? iv.hi - kEndNudgeRad : lo;
        const int segments = std::max(1, static_cast<int>(std::ceil((hi - lo) / step)));
        std::array<PlanarSample, 2> prev, prev2;
        for (int i = 0; i <= segments; ++i) {
            const double lambda = i == segments ? hi : lo + (hi - lo) * i / segments;
            const std::array<PlanarSample, 2> cur = evaluatePlanar(m_chain, goal, lambda);
            m_diagnostics.evaluations += 2;
            for (std::size_t e = 0; e < 2; ++e) {
                const PlanarSample &c = cur[e];
                const Step at{goal, e == 0 ? 1 : -1, q1Rad, baseCost};
                consider(c, q1Rad, baseCost, best);
                if (!c.feasible() && c.marginRad > m_leastInfeasible.marginRad)
                    m_leastInfeasible = c;
                if (i >= 1)
                    refineBetween(at, prev[e], c, best);
                // Where the limit margin peaks below zero (at an end or between samples), a feasible
                // island narrower than one step may hide.
                const PlanarSample &p = prev[e];
                if (i >= 1 && !p.feasible() && !c.feasible()
                    && ((i == 1 && p.marginRad > c.marginRad) || (i == segments && c.marginRad > p.marginRad)))
                    searchIsland(at, p, c, best);
                if (i >= 2 && !p.feasible() && p.marginRad > prev2[e].marginRad && p.marginRad >= c.marginRad)
                    searchIsland(at, prev2[e], c, best);
            }
            prev2 = prev;
            prev = cur;
        }
    }
    m_diagnostics.branches += 2;
}

PlanarSample IkSolverSpoonSearch::evaluate(const Step &at, double lambdaRad)
{
    ++m_diagnostics.evaluations;
    ++m_diagnostics.iterations;
    return evaluatePlanar(m_chain, at.goal, lambdaRad, at.elbow);
}

PlanarSample IkSolverSpoonSearch::boundary(const Step &at, const PlanarSample &in, const PlanarSample &out)
{
    int unused = 0;
    const double lambda = refineRoot([&](double l) { return evaluate(at, l).marginRad; }, in.lambdaRad,
                                     in.marginRad, out.lambdaRad, out.marginRad, kRootToleranceRad,
                                     kMaxRootIterations, unused);
    return evaluate(at, lambda);
}

PlanarSample IkSolverSpoonSearch::stationary(const Step &at, const PlanarSample &a, const PlanarSample &b)
{
    int unused = 0;
    const double lambda = refineRoot([&](double l) { return evaluate(at, l).dCost; }, a.lambdaRad, a.dCost,
                                     b.lambdaRad, b.dCost, kRootToleranceRad, kMaxRootIterations, unused);
    return evaluate(at, lambda);
}

void IkSolverSpoonSearch::refineBetween(const Step &at, const PlanarSample &p, const PlanarSample &c, Best &best)
{
    if (p.feasible() && c.feasible() && p.dCost < 0.0 && c.dCost > 0.0) {
        consider(stationary(at, p, c), at.q1Rad, at.baseCost, best);
    } else if (p.feasible() != c.feasible()) {
        // Refine the limit boundary only if the cost falls toward it (NaN: unknown).
        const PlanarSample &in = p.feasible() ? p : c;
        const PlanarSample &out = p.feasible() ? c : p;
        const double outward = out.lambdaRad - in.lambdaRad;
        if (outward * in.dCost > 0.0)
            return;
        const PlanarSample edge = boundary(at, in, out);
        consider(edge, at.q1Rad, at.baseCost, best);
        // Falling at `in` but rising at the edge: a minimum lies between them.
        if (outward * in.dCost < 0.0 && outward * edge.dCost > 0.0)
            consider(stationary(at, in, edge), at.q1Rad, at.baseCost, best);
    }
}

void IkSolverSpoonSearch::searchIsland(const Step &at, const PlanarSample &a, const PlanarSample &b, Best &best)
{
    int unused = 0;
    const double lambda = maximizeGolden([&](double l) { return evaluate(at, l).marginRad; }, a.lambdaRad,
                                         b.lambdaRad, 0.0, kMaxIslandIterations, unused);
    const PlanarSample peak = evaluate(at, lambda);
    if (!peak.feasible())
        return;
    // The island in lambda order: its two ends and the peak; then any minimum between them.
    const std::array<PlanarSample, 3> island{a.feasible() ? a : boundary(at, peak, a), peak,
                                             b.feasible() ? b : boundary(at, peak, b)};
    for (std::size_t k = 0; k < island.size(); ++k) {
        consider(island[k], at.q1Rad, at.baseCost, best);
        if (k > 0 && island[k - 1].dCost < 0.0 && island[k].dCost > 0.0)
            consider(stationary(at, island[k - 1], island[k]), at.q1Rad, at.baseCost, best);
    }
}

} // namespace spoonbot
