#include "cycle/motionpeaks.h"

#include "trajectory/peaksearch.h"

#include <cmath>

namespace spoonbot {

namespace {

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

} // namespace

MotionPeaks scanMotionPeaks(const SegmentMotion &motion)
{
    PeakThresholds all;
    all.fill(JointVector::Constant(-INFINITY));
    return scanMotionPeaks(motion, all);
}

MotionPeaks scanMotionPeaks(const SegmentMotion &motion, const PeakThresholds &refineAbove)
{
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
            Extremum best{-INFINITY, 0.0};
            for (int i = 0; i <= n; ++i) {
                values[static_cast<std::size_t>(i)] = quantityOf(jointOf(states[static_cast<std::size_t>(i)], joint), which);
                if (values[static_cast<std::size_t>(i)] > best.value)
                    best = Extremum{values[static_cast<std::size_t>(i)], i == n ? durationS : i * step};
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
                const Extremum refined = refineMaximum(f, (i > 0 ? i - 1 : 0) * step, (i < n ? i + 1 : n) * step);
                if (refined.value > best.value)
                    best = refined;
            }
            Peak &out = (*outputs[static_cast<std::size_t>(which)])[static_cast<std::size_t>(joint)];
            out = Peak{which == 1 ? -best.value : best.value, best.t};
        }
    }
    return peaks;
}

} // namespace spoonbot
