#include "trajectory/metrics.h"

#include "common/numberformat.h"
#include "common/polynomial.h"
#include "trajectory/peaksearch.h"

#include <array>
#include <cmath>
#include <vector>

namespace spoonbot {

namespace {

constexpr int kMetricIntervals = 1024;
//! A peak this little above its limit is rounding, not a violation.
constexpr double kLimitSlack = 1e-9;
//! A boundary rate differing from the profile's by more than this (relative, + absolute in
//! its unit) is a step.
constexpr double kStepTolerance = 1e-6;

double rateOf(const JointSample &s, int order)
{
    switch (order) {
    case 0: return s.qDeg;
    case 1: return s.vDegS;
    case 2: return s.aDegS2;
    default: return s.jDegS3;
    }
}

double limitOf(const JointLimits &l, int order)
{
    return order == 1 ? l.maxVelocityDegS : (order == 2 ? l.maxAccelDegS2 : l.maxJerkDegS3);
}

//! Lowest derivative (0..2) that steps at an end, or 3 if none does.
int firstStep(const JointSample &profile, const TrajectoryInput &in, int joint, bool atStart)
{
    for (int m = 1; m <= 2; ++m) {
        const double outside = atStart ? in.boundary.start(m)[joint] : in.boundary.end(m)[joint];
        const double inside = rateOf(profile, m);
        if (std::abs(inside - outside) > kStepTolerance * (1.0 + std::abs(outside)))
            return m;
    }
    return 3;
}

//! Interior roots, ascending, of one derivative of a polynomial joint in x = t / T.
using Roots = UnitRoots<kMaxCoefficients>;
//! Per quantity (q, v, a, j): interior roots of its derivative, where its extrema lie.
using CriticalPoints = std::array<Roots, 4>;

//! The roots of every derivative of q^(1..4) on (0, 1), isolated by the derivative chain
//! (common/polynomial.h). Exact up to rounding, no sampling.
CriticalPoints criticalPointsOf(const Trajectory &tr, int joint)
{
    const std::vector<double> perSecond = tr.coefficients(joint).value();
    const int n = static_cast<int>(perSecond.size()) - 1;
    // d[m] = d^m q / dx^m, degree n - m.
    std::array<Polynomial<kMaxCoefficients>, kMaxCoefficients> d{};
    d[0].degree = n;
    double scale = 1.0;
    for (int k = 0; k <= n; ++k, scale *= tr.durationS())
        d[0].c[static_cast<std::size_t>(k)] = perSecond[static_cast<std::size_t>(k)] * scale;
    for (int m = 1; m <= n; ++m)
        d[static_cast<std::size_t>(m)] = d[static_cast<std::size_t>(m - 1)].derivative();

    CriticalPoints critical;
    Roots below; // roots of d[m + 1]: none for the constant d[n]
    for (int m = n - 1; m >= 1; --m) {
        const Roots roots = rootsInUnitInterval(d[static_cast<std::size_t>(m)], below);
        if (m <= 4)
            critical[static_cast<std::size_t>(m - 1)] = roots;
        below = roots;
    }
    return critical;
}

//! Largest f over the ends and the critical points (x = t / T), the earliest on a tie.
template <typename F>
Peak maximumAt(const F &f, const Roots &critical, double durationS)
{
    Peak best{-INFINITY, 0.0};
    for (int k = -1; k <= critical.count; ++k) {
        const double tS = k < 0 ? 0.0 : (k < critical.count ? critical.x[static_cast<std::size_t>(k)] * durationS : durationS);
        const double value = f(tS);
        if (std::isnan(value))
            return Peak{value, tS};
        if (value > best.value)
            best = Peak{value, tS};
    }
    return best;
}

void addRateViolations(const Trajectory &tr, int joint, const JointMetrics &jm, std::vector<LimitViolation> &out)
{
    const TrajectoryInput &in = tr.input();
    const JointLimits &limits = in.limits[static_cast<std::size_t>(joint)];
    const int startStep = firstStep(jm.start, in, joint, true);
    const int endStep = firstStep(jm.end, in, joint, false);
    const std::array<const Peak *, 3> peaks{{&jm.velocity, &jm.acceleration, &jm.jerk}};
    for (int m = 1; m <= 3; ++m) {
        const auto quantity = static_cast<Quantity>(m);
        const double limit = limitOf(limits, m);
        if (m > startStep || m > endStep) {
            const double tS = m > startStep ? 0.0 : tr.durationS();
            out.push_back(LimitViolation{joint, quantity, INFINITY, limit, tS, true});
        } else if (peaks[static_cast<std::size_t>(m - 1)]->value > limit * (1.0 + kLimitSlack)) {
            const Peak &p = *peaks[static_cast<std::size_t>(m - 1)];
            out.push_back(LimitViolation{joint, quantity, p.value, limit, p.tS, false});
        }
    }
}

} // namespace

std::string LimitViolation::toString() const
{
    const std::string unit = unitOf(quantity);
    const std::string head = std::string(quantityName(quantity)) + " of joint " + std::to_string(joint + 1);
    if (unbounded) {
        return head + " is unbounded at t = " + formatNumber(tS, 6)
            + " s (a lower derivative steps there); limit is " + formatNumber(limit, 6) + " " + unit;
    }
    return head + " is " + formatNumber(value, 6) + " " + unit + " at t = " + formatNumber(tS, 6) + " s; limit is "
        + formatNumber(limit, 6) + " " + unit;
}

JointMetrics computeJointMetrics(const Trajectory &tr, int joint, std::vector<LimitViolation> *violations)
{
    JointMetrics jm;
    const double durationS = tr.durationS();
    const bool polynomial = tr.input().profile.kind == ProfileKind::Polynomial;
    const CriticalPoints critical = polynomial ? criticalPointsOf(tr, joint) : CriticalPoints{};
    const auto peakOf = [&](int order, double sign) {
        const auto f = [&](double t) {
            const double x = rateOf(tr.jointAt(joint, t), order);
            return order == 0 ? sign * x : std::abs(x);
        };
        const Peak e = polynomial ? maximumAt(f, critical[static_cast<std::size_t>(order)], durationS)
                                      : findMaximum(f, 0.0, durationS, kMetricIntervals);
        return Peak{sign * e.value, e.tS};
    };
    jm.velocity = peakOf(1, 1.0);
    jm.acceleration = peakOf(2, 1.0);
    jm.jerk = peakOf(3, 1.0);
    jm.highestPosition = peakOf(0, 1.0);
    jm.lowestPosition = peakOf(0, -1.0);
    jm.start = tr.jointAt(joint, 0.0);
    jm.middle = tr.jointAt(joint, 0.5 * durationS);
    jm.end = tr.jointAt(joint, durationS);
    if (!violations)
        return jm;

    const JointLimits &limits = tr.input().limits[static_cast<std::size_t>(joint)];
    if (jm.highestPosition.value > limits.maxDeg + kLimitSlack) {
        violations->push_back(LimitViolation{joint, Quantity::Position, jm.highestPosition.value, limits.maxDeg,
                                             jm.highestPosition.tS, false});
    }
    if (jm.lowestPosition.value < limits.minDeg - kLimitSlack) {
        violations->push_back(LimitViolation{joint, Quantity::Position, jm.lowestPosition.value, limits.minDeg,
                                             jm.lowestPosition.tS, false});
    }
    addRateViolations(tr, joint, jm, *violations);
    return jm;
}

TrajectoryMetrics computeMetrics(const Trajectory &tr)
{
    TrajectoryMetrics metrics;
    for (int i = 0; i < kJointCount; ++i)
        metrics.joints[static_cast<std::size_t>(i)] = computeJointMetrics(tr, i, &metrics.violations);
    return metrics;
}

} // namespace spoonbot
