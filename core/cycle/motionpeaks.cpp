#include "cycle/motionpeaks.h"

#include "common/polynomial.h"
#include "trajectory/peaksearch.h"

#include <cmath>
#include <optional>
#include <utility>

namespace spoonbot {

namespace {

//! A quintic's first derivative (a quartic) and the ones below it, and their roots.
using QuinticPolynomial = Polynomial<5>;
using QuinticRoots = UnitRoots<5>;

//! Signed value of quantity `which` (0 = q, 1 = -q, 2 = |v|, 3 = |a|, 4 = |j|).
double quantityOf(const JointSample &s, int which)
{
    switch (which) {
    case 0: return s.qDeg;
    case 1: return -s.qDeg;
    case 2: return std::abs(s.vDegS);
    case 3: return std::abs(s.aDegS2);
    default: return std::abs(s.jDegS3);
    }
}

JointSample jointOf(const JointState &s, int joint)
{
    return JointSample{s.q[joint], s.v[joint], s.a[joint], s.j[joint]};
}

//! Largest of sign * p at 0, 1 and the candidates, scaled by `unit`, as a peak in local time.
Peak largestOf(const QuinticPolynomial &p, const QuinticRoots &candidates, double sign, double unit, double durationS)
{
    Peak best{sign * p.at(0.0), 0.0};
    const auto consider = [&](double tau) {
        const double value = sign * p.at(tau);
        if (value > best.value)
            best = Peak{value, tau * durationS};
    };
    consider(1.0);
    for (int i = 0; i < candidates.count; ++i)
        consider(candidates.x[static_cast<std::size_t>(i)]);
    best.value *= unit;
    return best;
}

//! Peak of |p| from the peaks of p and -p.
Peak largestMagnitude(const QuinticPolynomial &p, const QuinticRoots &candidates, double unit, double durationS)
{
    const Peak high = largestOf(p, candidates, 1.0, unit, durationS);
    const Peak low = largestOf(p, candidates, -1.0, unit, durationS);
    return high.value >= low.value ? high : low;
}

//! Exact peaks of a quintic: every extremum of q, v, a, j lies at an end or at a root of the
//! next derivative, and those roots follow down the derivative chain (common/polynomial.h).
MotionPeaks quinticPeaks(const QuinticPiece &piece)
{
    const double durationS = piece.durationS();
    const double inv = 1.0 / durationS;
    MotionPeaks peaks;
    for (int joint = 0; joint < kJointCount; ++joint) {
        QuinticPolynomial dq; // dq/dtau, a quartic
        dq.degree = 4;
        for (int k = 1; k <= 5; ++k)
            dq.c[static_cast<std::size_t>(k - 1)] = k * piece.coefficient(k, joint);
        const QuinticPolynomial d2q = dq.derivative();
        const QuinticPolynomial d3q = d2q.derivative();
        const QuinticPolynomial d4q = d3q.derivative();
        const QuinticRoots none;
        const QuinticRoots r4 = rootsInUnitInterval(d4q, none);
        const QuinticRoots r3 = rootsInUnitInterval(d3q, r4);
        const QuinticRoots r2 = rootsInUnitInterval(d2q, r3);
        const QuinticRoots r1 = rootsInUnitInterval(dq, r2);
        const auto u = static_cast<std::size_t>(joint);
        peaks.highest[u] = Peak{-INFINITY, 0.0};
        peaks.lowest[u] = Peak{INFINITY, 0.0};
        const auto position = [&](double tau) {
            const double value = piece.jointAt(joint, tau * durationS).qDeg;
            if (value > peaks.highest[u].value)
                peaks.highest[u] = Peak{value, tau * durationS};
            if (value < peaks.lowest[u].value)
                peaks.lowest[u] = Peak{value, tau * durationS};
        };
        position(0.0);
        position(1.0);
        for (int i = 0; i < r1.count; ++i)
            position(r1.x[static_cast<std::size_t>(i)]);
        peaks.velocity[u] = largestMagnitude(dq, r2, inv, durationS);
        peaks.acceleration[u] = largestMagnitude(d2q, r3, inv * inv, durationS);
        peaks.jerk[u] = largestMagnitude(d3q, r4, inv * inv * inv, durationS);
    }
    return peaks;
}

//! Exact peaks of a rest-to-rest polynomial trajectory. Every joint follows one shape there,
//! q = q0 + delta s(t) (its coefficients are linear in start and goal), so the exact peaks of
//! the joint that moves most (computeJointMetrics) scale to all the others.
std::optional<MotionPeaks> sharedShapePeaks(const Trajectory &tr)
{
    const TrajectoryInput &in = tr.input();
    if (in.profile.kind != ProfileKind::Polynomial || !in.boundary.isRest())
        return std::nullopt;
    const JointVector delta = in.goalDeg - in.startDeg;
    int reference = 0;
    const double largest = delta.cwiseAbs().maxCoeff(&reference);
    MotionPeaks peaks;
    if (largest == 0.0) {
        for (int j = 0; j < kJointCount; ++j)
            peaks.highest[static_cast<std::size_t>(j)] = peaks.lowest[static_cast<std::size_t>(j)] = Peak{in.startDeg[j], 0.0};
        return peaks;
    }
    const JointMetrics m = computeJointMetrics(tr, reference);
    const double q0 = in.startDeg[reference];
    // Extremes of the shape s = (q - q0) / delta and where they occur.
    Peak sHigh{(m.highestPosition.value - q0) / delta[reference], m.highestPosition.tS};
    Peak sLow{(m.lowestPosition.value - q0) / delta[reference], m.lowestPosition.tS};
    if (sHigh.value < sLow.value)
        std::swap(sHigh, sLow);
    for (int j = 0; j < kJointCount; ++j) {
        const auto u = static_cast<std::size_t>(j);
        const double scale = std::abs(delta[j]) / largest;
        const Peak &up = delta[j] >= 0.0 ? sHigh : sLow;
        const Peak &down = delta[j] >= 0.0 ? sLow : sHigh;
        peaks.highest[u] = Peak{in.startDeg[j] + delta[j] * up.value, up.tS};
        peaks.lowest[u] = Peak{in.startDeg[j] + delta[j] * down.value, down.tS};
        peaks.velocity[u] = Peak{m.velocity.value * scale, m.velocity.tS};
        peaks.acceleration[u] = Peak{m.acceleration.value * scale, m.acceleration.tS};
        peaks.jerk[u] = Peak{m.jerk.value * scale, m.jerk.tS};
    }
    return peaks;
}

} // namespace

MotionPeaks scanMotionPeaks(const SegmentMotion &motion)
{
    PeakThresholds all;
    all.fill(JointVector::Constant(-INFINITY));
    return scanMotionPeaks(motion, all);
}

MotionPeaks scanMotionPeaks(const SegmentMotion &motion, const PeakThresholds &refineAbove)
{
    if (const auto *quintic = std::get_if<QuinticPiece>(&motion))
        return quinticPeaks(*quintic);
    if (const auto *trajectory = std::get_if<Trajectory>(&motion)) {
        if (std::optional<MotionPeaks> exact = sharedShapePeaks(*trajectory))
            return *exact;
    }
    constexpr int n = kPeakIntervals;
    const double durationS = motionDurationS(motion);
    const double step = durationS / n;
    std::array<JointState, n + 1> states;
    for (int i = 0; i <= n; ++i)
        states[static_cast<std::size_t>(i)] = motionAt(motion, i == n ? durationS : i * step);

    MotionPeaks peaks;
    std::array<std::array<Peak, kJointCount> *, 5> outputs{
        {&peaks.highest, &peaks.lowest, &peaks.velocity, &peaks.acceleration, &peaks.jerk}};
    for (int joint = 0; joint < kJointCount; ++joint) {
        for (int which = 0; which < 5; ++which) {
            std::array<double, n + 1> values;
            Peak best{-INFINITY, 0.0};
            for (int i = 0; i <= n; ++i) {
                values[static_cast<std::size_t>(i)] = quantityOf(jointOf(states[static_cast<std::size_t>(i)], joint), which);
                if (values[static_cast<std::size_t>(i)] > best.value)
                    best = Peak{values[static_cast<std::size_t>(i)], i == n ? durationS : i * step};
            }
            const double threshold =
                std::max(best.value - (1.0 - peaksearch::kCandidateFraction) * std::abs(best.value),
                         refineAbove[static_cast<std::size_t>(which)][joint]);
            const auto f = [&motion, joint, which](double t) {
                return quantityOf(std::visit([joint, t](const auto &m) { return m.jointAt(joint, t); }, motion), which);
            };
            for (int i = 0; i <= n; ++i) {
                const auto u = static_cast<std::size_t>(i);
                const bool rising = i == 0 || values[u] > values[u - 1];
                const bool notFalling = i == n || values[u] >= values[u + 1];
                if (!rising || !notFalling || values[u] < threshold)
                    continue;
                const Peak refined = refineMaximum(f, (i > 0 ? i - 1 : 0) * step, (i < n ? i + 1 : n) * step);
                if (refined.value > best.value)
                    best = refined;
            }
            Peak &out = (*outputs[static_cast<std::size_t>(which)])[static_cast<std::size_t>(joint)];
            out = Peak{which == 1 ? -best.value : best.value, best.tS};
        }
    }
    return peaks;
}

MotionPeaks stretchedPeaks(const MotionPeaks &peaks, double k)
{
    MotionPeaks out = peaks;
    const auto scale = [k](std::array<Peak, kJointCount> &quantity, double divisor) {
        for (Peak &p : quantity)
            p = Peak{p.value / divisor, p.tS * k};
    };
    scale(out.highest, 1.0);
    scale(out.lowest, 1.0);
    scale(out.velocity, k);
    scale(out.acceleration, k * k);
    scale(out.jerk, k * k * k);
    return out;
}

} // namespace spoonbot
