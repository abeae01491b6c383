// The 1-D search over the redundancy angle lambda in one vertical plane (one joint-1 choice).

#include "kinematics/iksolverspoonsearch.h"

#include "kinematics/bracketsearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace spoonbot {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kDegenerateMm2 = 1e-9; //!< [mm^2] wrist on the joint-2 axis: lambda is free
constexpr double kRootToleranceRad = 1e-12;
constexpr double kEndNudgeRad = 1e-9;
constexpr double kCostTolerance = 1e-15; //!< [1] a refined minimum may sit this far above the true one
constexpr int kMaxRootIterations = 60;
constexpr int kMaxIslandIterations = 40; //!< golden steps: a 15 deg bracket down to ~1e-6 deg
//! Near a reach end d cost / d lambda is dominated by the two-link singularity, so an end
//! sample's slope says nothing about the interior: every interval gets an interior sample.
constexpr int kMinSegments = 2;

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

//! True if the limit margin has a local maximum strictly between samples a < b.
bool marginPeaksBetween(const PlanarSample &a, const PlanarSample &b)
{
    return (a.dMargin > 0.0 && (b.dMargin < 0.0 || b.marginRad <= a.marginRad))
           || (b.dMargin < 0.0 && a.marginRad <= b.marginRad);
}

} // namespace

void IkSolverSpoonSearch::consider(const PlanarSample &s, double q1Rad, double baseCost, Best &best) const
{
    if (!s.feasible() || (best.found && baseCost + s.cost >= best.cost))
        return;
    best = Best{baseCost + s.cost, q1Rad, s, true};
}

IkSolverSpoonSearch::CostBound IkSolverSpoonSearch::costBound(const PlanarGoal &goal) const
{
    // Joints 2-4 sum to lambda minus their offsets (mod 2pi): for that sum, sum w_k e_k^2 is
    // smallest at e_k proportional to 1/w_k, giving (sum e)^2 / sum(1/w). Joint 5 is exact.
    CostBound b;
    b.seedLambdaRad = goal.seedRad[0] + goal.seedRad[1] + goal.seedRad[2] + m_chain.offsetRad[0]
                      + m_chain.offsetRad[1] + m_chain.offsetRad[2];
    b.sumWeight = 1.0 / (1.0 / m_chain.weight[0] + 1.0 / m_chain.weight[1] + 1.0 / m_chain.weight[2]);
    b.lambda5Rad = goal.phi5Rad - m_chain.offsetRad[3] - goal.seedRad[3];
    b.weight5 = m_chain.weight[3];
    return b;
}

double IkSolverSpoonSearch::CostBound::over(double lo, double hi) const
{
    // A convex quadratic per turn count m of the sum; lo..hi is shorter than a turn, so the
    // three turns nearest its middle cover it.
    const double mid = 0.5 * (lo + hi);
    const double m0 = std::round((seedLambdaRad - mid) / kTwoPi);
    double least = std::numeric_limits<double>::infinity();
    for (double m = m0 - 1.0; m <= m0 + 1.0; m += 1.0) {
        const double centre = seedLambdaRad - kTwoPi * m;
        const double at = std::clamp((sumWeight * centre + weight5 * lambda5Rad) / (sumWeight + weight5), lo, hi);
        least = std::min(least, sumWeight * (at - centre) * (at - centre)
                                    + weight5 * (at - lambda5Rad) * (at - lambda5Rad));
    }
    return least;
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
    m_diagnostics.branches += 2;
    const CostBound bound = costBound(goal);
    auto hopeless = [&](double lo, double hi) { return best.found && baseCost + bound.over(lo, hi) >= best.cost; };

    // The seed's own lambda is tried first: from a seed that solves the target, it is the answer,
    // and a near seed gives a good bound for pruning the rest early.
    for (int n = 0; n < count; ++n) {
        const Interval &iv = intervals[static_cast<std::size_t>(n)];
        const double lambda = wrapFrom(bound.seedLambdaRad, iv.lo);
        if (lambda <= iv.hi && !hopeless(lambda, lambda)) {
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
        const int segments = std::clamp(static_cast<int>(std::ceil((hi - lo) / step)), kMinSegments, kMaxSegments);
        const Grid grid{goal, q1Rad, baseCost, lo, hi, segments};
        // Outward from the segment with the lowest bound, so the best answer comes early and the
        // bound prunes the rest; segments that cannot beat the best are never sampled.
        int start = 0;
        double startBound = std::numeric_limits<double>::infinity();
        for (int k = 0; k < segments; ++k) {
            const double b = bound.over(grid.lambda(k), grid.lambda(k + 1));
            if (b < startBound) {
                startBound = b;
                start = k;
            }
        }
        std::fill(m_gridDone.begin(), m_gridDone.begin() + segments + 1, false);
        for (int k = start; k < segments; ++k)
            if (!hopeless(grid.lambda(k), grid.lambda(k + 1)))
                searchSegment(grid, k, best);
        for (int k = start - 1; k >= 0; --k)
            if (!hopeless(grid.lambda(k), grid.lambda(k + 1)))
                searchSegment(grid, k, best);
    }
}

const std::array<PlanarSample, 2> &IkSolverSpoonSearch::gridSample(const Grid &grid, int i, Best &best)
{
    auto &cur = m_grid[static_cast<std::size_t>(i)];
    if (m_gridDone[static_cast<std::size_t>(i)])
        return cur;
    m_gridDone[static_cast<std::size_t>(i)] = true;
    cur = evaluatePlanar(m_chain, grid.goal, grid.lambda(i));
    m_diagnostics.evaluations += 2;
    for (const PlanarSample &c : cur) {
        consider(c, grid.q1Rad, grid.baseCost, best);
        if (!c.feasible() && c.marginRad > m_leastInfeasible.marginRad)
            m_leastInfeasible = c;
    }
    return cur;
}

void IkSolverSpoonSearch::searchSegment(const Grid &grid, int k, Best &best)
{
    const std::array<PlanarSample, 2> &a = gridSample(grid, k, best);
    const std::array<PlanarSample, 2> &b = gridSample(grid, k + 1, best);
    for (std::size_t e = 0; e < 2; ++e) {
        const Step at{grid.goal, e == 0 ? 1 : -1, grid.q1Rad, grid.baseCost};
        refineBetween(at, a[e], b[e], best);
        // Where the limit margin peaks below zero, a feasible island narrower than one step may hide.
        if (!a[e].feasible() && !b[e].feasible() && marginPeaksBetween(a[e], b[e]))
            searchIsland(at, a[e], b[e], best);
    }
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
    // Past a lower limit a joint wraps by a full turn, so the cost is smooth only where feasible:
    // an infeasible step stops the cubic search and the slope's sign change is refined instead.
    bool smooth = true;
    auto costAndSlope = [&](double l) {
        const PlanarSample s = evaluate(at, l);
        smooth = smooth && s.feasible();
        return std::pair{s.cost, smooth ? s.dCost : std::numeric_limits<double>::quiet_NaN()};
    };
    double lambda = minimizeCubic(costAndSlope, a.lambdaRad, a.cost, a.dCost, b.lambdaRad, b.cost, b.dCost,
                                  kRootToleranceRad, kCostTolerance, kMaxRootIterations, unused);
    if (!smooth)
        lambda = refineRoot([&](double l) { return evaluate(at, l).dCost; }, a.lambdaRad, a.dCost, b.lambdaRad,
                            b.dCost, kRootToleranceRad, kMaxRootIterations, unused);
    return evaluate(at, lambda);
}

void IkSolverSpoonSearch::refineBetween(const Step &at, const PlanarSample &p, const PlanarSample &c, Best &best)
{
    if (p.feasible() && c.feasible() && p.dCost < 0.0 && c.dCost > 0.0) {
        const PlanarSample low = stationary(at, p, c);
        consider(low, at.q1Rad, at.baseCost, best);
        // The cost falls from both samples toward a minimum beyond a limit: on each side the
        // best feasible point is where that limit is reached.
        if (!low.feasible()) {
            consider(boundary(at, p, low), at.q1Rad, at.baseCost, best);
            consider(boundary(at, c, low), at.q1Rad, at.baseCost, best);
        }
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
