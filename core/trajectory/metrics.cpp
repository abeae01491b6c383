#include "trajectory/metrics.h"

#include "common/numberformat.h"
#include "trajectory/peaksearch.h"

#include <cmath>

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

void addRateViolations(const Trajectory &tr, int joint, const JointMetrics &jm, std::vector<LimitViolation> &out)
{
    const TrajectoryInput &in = tr.input();
    const JointLimits &limits = in.limits[static_cast<std::size_t>(joint)];
    const int startStep = firstStep(jm.start, in, joint, true);
    const int endStep = firstStep(jm.end, in, joint, false);
    const std::array<const Peak *, 3> peaks{{&jm.velocity, &jm.acceleration, &jm.jerk}};
    for (int m = 1; m <= 3; ++m) {
        const auto quantity = static_cast<LimitQuantity>(m);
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

const char *quantityName(LimitQuantity quantity)
{
    switch (quantity) {
    case LimitQuantity::Position: return "position";
    case LimitQuantity::Velocity: return "velocity";
    case LimitQuantity::Acceleration: return "acceleration";
    case LimitQuantity::Jerk: return "jerk";
    }
    return "unknown";
}

const char *unitOf(LimitQuantity quantity)
{
    switch (quantity) {
    case LimitQuantity::Position: return "deg";
    case LimitQuantity::Velocity: return "deg/s";
    case LimitQuantity::Acceleration: return "deg/s^2";
    case LimitQuantity::Jerk: return "deg/s^3";
    }
    return "";
}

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

TrajectoryMetrics computeMetrics(const Trajectory &tr)
{
    TrajectoryMetrics metrics;
    const double durationS = tr.durationS();
    for (int i = 0; i < kJointCount; ++i) {
        JointMetrics &jm = metrics.joints[static_cast<std::size_t>(i)];
        const auto peakOf = [&](int order, double sign) {
            const auto f = [&](double t) {
                const double x = rateOf(tr.jointAt(i, t), order);
                return order == 0 ? sign * x : std::abs(x);
            };
            const Extremum e = findMaximum(f, 0.0, durationS, kMetricIntervals);
            return Peak{sign * e.value, e.t};
        };
        jm.velocity = peakOf(1, 1.0);
        jm.acceleration = peakOf(2, 1.0);
        jm.jerk = peakOf(3, 1.0);
        jm.highestPosition = peakOf(0, 1.0);
        jm.lowestPosition = peakOf(0, -1.0);
        jm.start = tr.jointAt(i, 0.0);
        jm.middle = tr.jointAt(i, 0.5 * durationS);
        jm.end = tr.jointAt(i, durationS);

        const JointLimits &limits = tr.input().limits[static_cast<std::size_t>(i)];
        if (jm.highestPosition.value > limits.maxDeg + kLimitSlack) {
            metrics.violations.push_back(LimitViolation{i, LimitQuantity::Position, jm.highestPosition.value,
                                                        limits.maxDeg, jm.highestPosition.tS, false});
        }
        if (jm.lowestPosition.value < limits.minDeg - kLimitSlack) {
            metrics.violations.push_back(LimitViolation{i, LimitQuantity::Position, jm.lowestPosition.value,
                                                        limits.minDeg, jm.lowestPosition.tS, false});
        }
        addRateViolations(tr, i, jm, metrics.violations);
    }
    return metrics;
}

} // namespace spoonbot
