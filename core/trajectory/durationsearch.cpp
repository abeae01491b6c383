#include "trajectory/durationsearch.h"

#include "common/numberformat.h"
#include "trajectory/peaksearch.h"
#include "trajectory/planner.h"
#include "trajectory/trajectory.h"

#include <cmath>
#include <string>

namespace spoonbot {

namespace {

constexpr int kSearchIntervals = 256;
constexpr double kRelativeTolerance = 1e-12;

double rateOf(const JointSample &s, int order)
{
    switch (order) {
    case 1: return s.vDegS;
    case 2: return s.aDegS2;
    default: return s.jDegS3;
    }
}

double rateLimit(const JointLimits &l, int order)
{
    return order == 1 ? l.maxVelocityDegS : (order == 2 ? l.maxAccelDegS2 : l.maxJerkDegS3);
}

struct Excess
{
    int joint = -1; //!< -1 = within all limits
    int order = 0;  //!< 1 velocity, 2 acceleration, 3 jerk
};

Excess firstExcess(const TrajectoryInput &input, double durationS)
{
    const Trajectory trial(input, durationS, JerkShape{});
    const int rates = boundedRateCount(input.profile);
    for (int i = 0; i < kJointCount; ++i) {
        for (int m = 1; m <= rates; ++m) {
            const auto magnitude = [&](double t) { return std::abs(rateOf(trial.jointAt(i, t), m)); };
            const double peak = findMaximum(magnitude, 0.0, durationS, kSearchIntervals).value;
            if (!(peak <= rateLimit(input.limits[static_cast<std::size_t>(i)], m)))
                return Excess{i, m};
        }
    }
    return Excess{};
}

} // namespace

Result<double> searchMinimumDurationS(const TrajectoryInput &input)
{
    double lo = kMinPlanDurationS;
    Excess excess = firstExcess(input, lo);
    if (excess.joint < 0)
        return lo;
    double hi = lo;
    while (excess.joint >= 0) {
        lo = hi;
        hi *= kSearchGrowth;
        if (hi > kMaxSearchDurationS) {
            static const char *const kNames[] = {"", "velocity", "acceleration", "jerk"};
            const Excess last = firstExcess(input, lo);
            return Error{ErrorCode::Infeasible,
                         "no duration up to " + formatNumber(kMaxSearchDurationS, 6) + " s keeps the "
                             + kNames[last.order] + " of joint " + std::to_string(last.joint + 1)
                             + " within its limit with these boundary conditions",
                         last.joint};
        }
        excess = firstExcess(input, hi);
    }
    while (hi - lo > kRelativeTolerance * hi) {
        const double mid = 0.5 * (lo + hi);
        (firstExcess(input, mid).joint < 0 ? hi : lo) = mid;
    }
    return hi;
}

} // namespace spoonbot
