#include "cycle/viaplanner.h"

#include "cycle/minimumjerkspline.h"
#include "cycle/motionpeaks.h"
#include "cycle/planlimits.h"
#include "common/numberformat.h"
#include "trajectory/planner.h"
#include "trajectory/polynomialbasis.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

namespace {

//! Planned peaks land this far below the limits, so rounding never reads as a violation.
constexpr double kTimingMargin = 1e-6;

VoidResult validate(const ViaInput &in)
{
    if (in.waypointsDeg.size() < 2) {
        return Error{ErrorCode::InvalidArgument,
                     "waypoints: " + std::to_string(in.waypointsDeg.size()) + " given; at least 2 needed"};
    }
    if (!in.durationsS.empty() && in.durationsS.size() != in.waypointsDeg.size() - 1) {
        return Error{ErrorCode::InvalidArgument, "times: " + std::to_string(in.durationsS.size()) + " given for "
                                                     + std::to_string(in.waypointsDeg.size() - 1) + " segments"};
    }
    for (std::size_t k = 0; k < in.durationsS.size(); ++k) {
        if (!std::isfinite(in.durationsS[k]) || in.durationsS[k] <= 0.0) {
            return Error{ErrorCode::InvalidArgument, "time of segment " + std::to_string(k + 1) + " is "
                                                         + formatNumber(in.durationsS[k], 6) + " s; must be > 0"};
        }
    }
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = in.limits[static_cast<std::size_t>(j)];
        if (!(l.maxVelocityDegS > 0.0 && l.maxAccelDegS2 > 0.0 && l.maxJerkDegS3 > 0.0 && l.minDeg < l.maxDeg)) {
            return Error{ErrorCode::InvalidArgument,
                         "limits of joint " + std::to_string(j + 1) + " must have min < max and rates > 0", j};
        }
    }
    for (std::size_t w = 0; w < in.waypointsDeg.size(); ++w) {
        for (int j = 0; j < kJointCount; ++j) {
            const double q = in.waypointsDeg[w][j];
            const JointLimits &l = in.limits[static_cast<std::size_t>(j)];
            if (!std::isfinite(q)) {
                return Error{ErrorCode::InvalidArgument,
                             "waypoint " + std::to_string(w + 1) + " joint " + std::to_string(j + 1) + " is not a number", j};
            }
            if (q < l.minDeg || q > l.maxDeg) {
                return Error{ErrorCode::JointLimit, "waypoint " + std::to_string(w + 1) + " joint " + std::to_string(j + 1)
                                                        + " is " + formatNumber(q, 6) + " deg; limits are "
                                                        + formatNumber(l.minDeg, 6) + ".." + formatNumber(l.maxDeg, 6) + " deg",
                             j};
            }
        }
    }
    if (in.mode == ViaMode::Stop && !stopsAtRest(in.profile)) {
        return Error{ErrorCode::Infeasible, "profile " + toString(in.profile)
                                                + " does not start and end at rest; stop mode needs one that does"};
    }
    return Done{};
}

std::string phaseName(const ViaInput &in, std::size_t segment)
{
    return in.phase.empty() ? "segment_" + std::to_string(segment + 1) : in.phase;
}

//! Shortest rest-to-rest quintic of every segment: the starting point of smooth timing.
std::vector<double> restQuinticDurationsS(const ViaInput &in)
{
    const RestPeakFactors &f = PolynomialBasis::instance().restPeaks(5);
    std::vector<double> durations;
    for (std::size_t k = 0; k + 1 < in.waypointsDeg.size(); ++k) {
        double t = kMinViaSegmentS;
        for (int j = 0; j < kJointCount; ++j) {
            const double delta = std::abs(in.waypointsDeg[k + 1][j] - in.waypointsDeg[k][j]);
            const JointLimits &l = in.limits[static_cast<std::size_t>(j)];
            t = std::max({t, f.velocity * delta / l.maxVelocityDegS, std::sqrt(f.acceleration * delta / l.maxAccelDegS2),
                          std::cbrt(f.jerk * delta / l.maxJerkDegS3)});
        }
        durations.push_back(t);
    }
    return durations;
}

//! Per joint, v / vMax, sqrt(a / aMax), cbrt(j / jMax) at its worst: the time stretch that
//! makes that rate just touch its limit.
double loadOf(const MotionPeaks &p, const std::array<JointLimits, kJointCount> &limits)
{
    double k = 0.0;
    for (int j = 0; j < kJointCount; ++j) {
        const auto u = static_cast<std::size_t>(j);
        k = std::max({k, p.velocity[u].value / limits[u].maxVelocityDegS,
                      std::sqrt(p.acceleration[u].value / limits[u].maxAccelDegS2),
                      std::cbrt(p.jerk[u].value / limits[u].maxJerkDegS3)});
    }
    return k;
}

//! Plans the spline; with times from the limits also fills `peaks` (exact, one per segment,
//! motionpeaks.h), which the timing needs anyway and the limit check can reuse.
Result<JointPlan> planSmooth(const ViaInput &in, std::vector<MotionPeaks> &peaks)
{
    const bool fromLimits = in.durationsS.empty();
    Result<std::vector<QuinticPiece>> pieces =
        minimumJerkSpline(in.waypointsDeg, fromLimits ? restQuinticDurationsS(in) : in.durationsS);
    if (!pieces)
        return pieces.error();
    // Scaling every duration by k gives the same spline in normalised time (its knot rates
    // scale with the durations), so the pieces are stretched instead of solved again: k is
    // the stretch that makes the worst rate just touch its limit.
    double k = 0.0;
    if (fromLimits) {
        for (const QuinticPiece &piece : *pieces) {
            peaks.push_back(scanMotionPeaks(SegmentMotion(piece)));
            k = std::max(k, loadOf(peaks.back(), in.limits));
        }
        k *= 1.0 + kTimingMargin;
        for (MotionPeaks &p : peaks)
            p = k > 0.0 ? stretchedPeaks(p, k) : p;
    }
    JointPlan plan;
    for (std::size_t s = 0; s < pieces->size(); ++s)
        plan.append(phaseName(in, s), k > 0.0 ? (*pieces)[s].stretched(k) : (*pieces)[s], in.carrying);
    return plan;
}

Result<JointPlan> planStop(const ViaInput &in)
{
    JointPlan plan;
    for (std::size_t k = 0; k + 1 < in.waypointsDeg.size(); ++k) {
        TrajectoryInput segment;
        segment.startDeg = in.waypointsDeg[k];
        segment.goalDeg = in.waypointsDeg[k + 1];
        segment.profile = in.profile;
        segment.limits = in.limits;
        if (!in.durationsS.empty())
            segment.durationS = in.durationsS[k];
        Result<Trajectory> trajectory = planTrajectory(segment);
        if (!trajectory) {
            Error e = trajectory.error();
            e.message = "segment " + std::to_string(k + 1) + ": " + e.message;
            return e;
        }
        plan.append(phaseName(in, k), std::move(trajectory).value(), in.carrying);
    }
    return plan;
}

} // namespace

const char *viaModeName(ViaMode mode) { return mode == ViaMode::Stop ? "stop" : "smooth"; }

Result<ViaMode> parseViaMode(const std::string &name)
{
    if (name == "stop")
        return ViaMode::Stop;
    if (name == "smooth")
        return ViaMode::Smooth;
    return Error{ErrorCode::InvalidArgument, "mode '" + name + "' is unknown; use stop or smooth"};
}

bool stopsAtRest(const ProfileSpec &profile)
{
    return profile.kind != ProfileKind::Polynomial || profile.order >= 3;
}

Result<JointPlan> planVia(const ViaInput &input)
{
    if (VoidResult valid = validate(input); !valid)
        return valid.error();
    std::vector<MotionPeaks> peaks;
    Result<JointPlan> plan = input.mode == ViaMode::Smooth ? planSmooth(input, peaks) : planStop(input);
    if (!plan)
        return plan;
    const std::vector<LimitViolation> violations =
        peaks.empty() ? findLimitViolations(*plan, input.limits) : findLimitViolations(*plan, input.limits, peaks);
    if (violations.empty())
        return plan;
    const LimitViolation &first = violations.front();
    if (first.quantity != Quantity::Position)
        return limitError(*plan, first, "give longer segment times or leave them to the limits");
    return limitError(*plan, first, "the path overshoots between waypoints; move the waypoints, even out the segment "
                                    "times or use stop mode");
}

} // namespace spoonbot
