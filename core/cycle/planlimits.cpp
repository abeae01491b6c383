#include "cycle/planlimits.h"

namespace spoonbot {

namespace {

//! A peak this little above its limit is rounding, not a violation.
constexpr double kLimitSlack = 1e-9;
//! Sampled peaks within this share of a limit (or of the position range) are refined; a
//! sampled peak of these smooth motions is never further below the true one.
constexpr double kRefineMargin = 0.1;

PeakThresholds refineNearLimits(const std::array<JointLimits, kJointCount> &limits)
{
    PeakThresholds t;
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = limits[static_cast<std::size_t>(j)];
        const double margin = kRefineMargin * (l.maxDeg - l.minDeg);
        t[0][j] = l.maxDeg - margin;
        t[1][j] = -l.minDeg - margin;
        t[2][j] = (1.0 - kRefineMargin) * l.maxVelocityDegS;
        t[3][j] = (1.0 - kRefineMargin) * l.maxAccelDegS2;
        t[4][j] = (1.0 - kRefineMargin) * l.maxJerkDegS3;
    }
    return t;
}

bool above(double value, double limit) { return value > limit + kLimitSlack * std::abs(limit) + 1e-12; }

//! A Cartesian piece's bounds as peaks: a bound has no time of its own.
MotionPeaks peaksOf(const CartesianPieceBounds &b)
{
    MotionPeaks p;
    for (int j = 0; j < kJointCount; ++j) {
        const auto u = static_cast<std::size_t>(j);
        p.highest[u] = Peak{b.highestDeg[j], 0.0};
        p.lowest[u] = Peak{b.lowestDeg[j], 0.0};
        p.velocity[u] = Peak{b.velocityDegS[j], 0.0};
        p.acceleration[u] = Peak{b.accelDegS2[j], 0.0};
        p.jerk[u] = Peak{b.jerkDegS3[j], 0.0};
    }
    return p;
}

void appendViolations(const PlanSegment &segment, const MotionPeaks &peaks,
                      const std::array<JointLimits, kJointCount> &limits, std::vector<LimitViolation> &out)
{
    const int rates = boundedRates(segment.motion);
    for (int joint = 0; joint < kJointCount; ++joint) {
        const auto u = static_cast<std::size_t>(joint);
        const JointLimits &l = limits[u];
        const double t0 = segment.startS;
        if (above(peaks.highest[u].value, l.maxDeg))
            out.push_back({joint, Quantity::Position, peaks.highest[u].value, l.maxDeg, t0 + peaks.highest[u].tS, false});
        if (above(-peaks.lowest[u].value, -l.minDeg))
            out.push_back({joint, Quantity::Position, peaks.lowest[u].value, l.minDeg, t0 + peaks.lowest[u].tS, false});
        const std::array<std::pair<const Peak *, double>, 3> checks{
            {{&peaks.velocity[u], l.maxVelocityDegS},
             {&peaks.acceleration[u], l.maxAccelDegS2},
             {&peaks.jerk[u], l.maxJerkDegS3}}};
        for (int m = 1; m <= rates; ++m) {
            const auto &[peak, limit] = checks[static_cast<std::size_t>(m - 1)];
            if (above(peak->value, limit))
                out.push_back({joint, static_cast<Quantity>(m), peak->value, limit, t0 + peak->tS, false});
        }
    }
}

} // namespace

int boundedRates(const SegmentMotion &motion)
{
    if (const auto *trajectory = std::get_if<Trajectory>(&motion))
        return boundedRateCount(trajectory->input().profile);
    if (const auto *cartesian = std::get_if<CartesianPiece>(&motion))
        return boundedRateCount(cartesian->timingProfile());
    return 3;
}

std::vector<LimitViolation> findLimitViolations(const JointPlan &plan,
                                                const std::array<JointLimits, kJointCount> &limits)
{
    std::vector<LimitViolation> out;
    const PeakThresholds thresholds = refineNearLimits(limits);
    for (const PlanSegment &segment : plan.segments()) {
        // A Cartesian piece whose bounds keep every limit cannot break one and is not sampled;
        // lines are slow, so this is the usual case.
        if (const auto *piece = std::get_if<CartesianPiece>(&segment.motion)) {
            std::vector<LimitViolation> reached;
            appendViolations(segment, peaksOf(piece->bounds()), limits, reached);
            if (reached.empty())
                continue;
        }
        appendViolations(segment, scanMotionPeaks(segment.motion, thresholds), limits, out);
    }
    return out;
}

std::vector<LimitViolation> findLimitViolations(const JointPlan &plan,
                                                const std::array<JointLimits, kJointCount> &limits,
                                                const std::vector<MotionPeaks> &peaks)
{
    std::vector<LimitViolation> out;
    for (std::size_t s = 0; s < plan.segments().size() && s < peaks.size(); ++s)
        appendViolations(plan.segments()[s], peaks[s], limits, out);
    return out;
}

Error limitError(const JointPlan &plan, const LimitViolation &violation, const std::string &hint)
{
    std::string message = "phase " + plan.phaseAt(violation.tS) + ": " + violation.toString();
    if (!hint.empty())
        message += "; " + hint;
    return Error{ErrorCode::JointLimit, message, violation.joint};
}

} // namespace spoonbot
