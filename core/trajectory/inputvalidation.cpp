#include "trajectory/inputvalidation.h"

#include "common/numberformat.h"

#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace spoonbot {

namespace {

struct DerivativeName
{
    const char *quantity;
    const char *symbol;
    const char *unit;
};

//! Index = derivative order 1..4.
constexpr std::array<DerivativeName, kMaxBoundaryDerivative + 1> kDerivatives{{
    {"position", "q", "deg"},
    {"velocity", "v", "deg/s"},
    {"acceleration", "a", "deg/s^2"},
    {"jerk", "j", "deg/s^3"},
    {"snap", "s", "deg/s^4"},
}};

std::string jointText(int joint) { return "joint " + std::to_string(joint + 1); }

Error fail(ErrorCode code, int joint, const std::string &message) { return Error{code, message, joint}; }

//! "start velocity (v0)" / "end jerk (jf)"
std::string boundaryName(bool atStart, int order)
{
    const DerivativeName &d = kDerivatives[static_cast<std::size_t>(order)];
    return std::string(atStart ? "start " : "end ") + d.quantity + " (" + d.symbol + (atStart ? "0" : "f") + ")";
}

double rateLimit(const JointLimits &limits, int order)
{
    switch (order) {
    case 1: return limits.maxVelocityDegS;
    case 2: return limits.maxAccelDegS2;
    case 3: return limits.maxJerkDegS3;
    default: return INFINITY; // snap has no limit
    }
}

VoidResult checkFinite(const TrajectoryInput &in)
{
    for (int i = 0; i < kJointCount; ++i) {
        const auto bad = [&](const std::string &what, double value, const char *unit) {
            return fail(ErrorCode::InvalidArgument, i,
                        what + " of " + jointText(i) + " is " + formatNumber(value, 6) + " " + unit + "; must be finite");
        };
        if (!std::isfinite(in.startDeg[i]))
            return bad("start position", in.startDeg[i], "deg");
        if (!std::isfinite(in.goalDeg[i]))
            return bad("goal position", in.goalDeg[i], "deg");
        for (int m = 1; m <= kMaxBoundaryDerivative; ++m) {
            const char *unit = kDerivatives[static_cast<std::size_t>(m)].unit;
            if (!std::isfinite(in.boundary.start(m)[i]))
                return bad(boundaryName(true, m), in.boundary.start(m)[i], unit);
            if (!std::isfinite(in.boundary.end(m)[i]))
                return bad(boundaryName(false, m), in.boundary.end(m)[i], unit);
        }
        const JointLimits &l = in.limits[static_cast<std::size_t>(i)];
        const std::array<std::pair<const char *, double>, 5> fields{{
            {"min position limit", l.minDeg},
            {"max position limit", l.maxDeg},
            {"max velocity", l.maxVelocityDegS},
            {"max acceleration", l.maxAccelDegS2},
            {"max jerk", l.maxJerkDegS3},
        }};
        const std::array<const char *, 5> units{{"deg", "deg", "deg/s", "deg/s^2", "deg/s^3"}};
        for (std::size_t f = 0; f < fields.size(); ++f) {
            if (!std::isfinite(fields[f].second))
                return bad(fields[f].first, fields[f].second, units[f]);
        }
    }
    if (in.durationS && !std::isfinite(*in.durationS)) {
        return fail(ErrorCode::InvalidArgument, -1,
                    "duration is " + formatNumber(*in.durationS, 6) + " s; must be finite");
    }
    return Done{};
}

VoidResult checkLimits(const TrajectoryInput &in)
{
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = in.limits[static_cast<std::size_t>(i)];
        if (!(l.minDeg < l.maxDeg)) {
            return fail(ErrorCode::InvalidArgument, i,
                        "position limits of " + jointText(i) + " are [" + formatNumber(l.minDeg, 6) + ", "
                            + formatNumber(l.maxDeg, 6) + "] deg; min must be < max");
        }
        for (int m = 1; m <= 3; ++m) {
            const double limit = rateLimit(l, m);
            if (!(limit > 0.0)) {
                const DerivativeName &d = kDerivatives[static_cast<std::size_t>(m)];
                return fail(ErrorCode::InvalidArgument, i,
                            std::string("max ") + d.quantity + " of " + jointText(i) + " is "
                                + formatNumber(limit, 6) + " " + d.unit + "; must be > 0");
            }
        }
    }
    return Done{};
}

VoidResult checkPositions(const TrajectoryInput &in)
{
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = in.limits[static_cast<std::size_t>(i)];
        const auto range = [&] { return "[" + formatNumber(l.minDeg, 6) + ", " + formatNumber(l.maxDeg, 6) + "] deg"; };
        if (in.startDeg[i] < l.minDeg || in.startDeg[i] > l.maxDeg) {
            return fail(ErrorCode::JointLimit, i,
                        "start position of " + jointText(i) + " is " + formatNumber(in.startDeg[i], 6)
                            + " deg; outside the limits " + range());
        }
        if (in.goalDeg[i] < l.minDeg || in.goalDeg[i] > l.maxDeg) {
            return fail(ErrorCode::JointLimit, i,
                        "goal position of " + jointText(i) + " is " + formatNumber(in.goalDeg[i], 6)
                            + " deg; outside the limits " + range());
        }
    }
    return Done{};
}

VoidResult checkBoundaryRates(const TrajectoryInput &in)
{
    for (int i = 0; i < kJointCount; ++i) {
        for (int m = 1; m <= 3; ++m) {
            const double limit = rateLimit(in.limits[static_cast<std::size_t>(i)], m);
            for (const bool atStart : {true, false}) {
                const double value = atStart ? in.boundary.start(m)[i] : in.boundary.end(m)[i];
                if (std::abs(value) > limit) {
                    const char *unit = kDerivatives[static_cast<std::size_t>(m)].unit;
                    return fail(ErrorCode::JointLimit, i,
                                boundaryName(atStart, m) + " of " + jointText(i) + " is " + formatNumber(value, 6)
                                    + " " + unit + "; limit is " + formatNumber(limit, 6) + " " + unit);
                }
            }
        }
    }
    return Done{};
}

//! Lowest order whose conditions include derivative m at that end.
int minimumOrderFor(bool atStart, int m) { return atStart ? 2 * m : 2 * m + 1; }

VoidResult checkBoundaryFeasible(const TrajectoryInput &in)
{
    const ProfileSpec &p = in.profile;
    const bool polynomial = p.kind == ProfileKind::Polynomial;
    for (int i = 0; i < kJointCount; ++i) {
        for (int m = 1; m <= kMaxBoundaryDerivative; ++m) {
            for (const bool atStart : {true, false}) {
                const double value = atStart ? in.boundary.start(m)[i] : in.boundary.end(m)[i];
                if (value == 0.0)
                    continue;
                const std::string what = boundaryName(atStart, m) + " of " + jointText(i) + " is "
                    + formatNumber(value, 6) + " " + kDerivatives[static_cast<std::size_t>(m)].unit;
                // The S-curve (time-optimal planner) starts from any v0, a0 and ends at any vf.
                const bool otgCondition = atStart ? m <= 2 : m == 1;
                if (p.kind == ProfileKind::SCurve && otgCondition && in.durationS)
                    return fail(ErrorCode::Infeasible, i, "scurve from or to motion takes its duration from the limits; "
                                                          "omit the duration (" + what + ")");
                if (p.kind == ProfileKind::SCurve && otgCondition)
                    continue;
                if (p.kind == ProfileKind::SCurve)
                    return fail(ErrorCode::Infeasible, i, "scurve meets only v0, a0 and vf; " + what);
                if (!polynomial)
                    return fail(ErrorCode::Infeasible, i, toString(p) + " is rest-to-rest only; " + what);
                const int count = atStart ? startConditionCount(p.order) : endConditionCount(p.order);
                if (m >= count) {
                    return fail(ErrorCode::Infeasible, i,
                                toString(p) + " (order " + std::to_string(p.order) + ") cannot meet the " + what
                                    + "; it needs order >= " + std::to_string(minimumOrderFor(atStart, m)));
                }
            }
        }
    }
    return Done{};
}

} // namespace

VoidResult validateInput(const TrajectoryInput &in)
{
    if (VoidResult s = checkFinite(in); !s)
        return s;
    if (in.durationS && !(*in.durationS > 0.0)) {
        return fail(ErrorCode::InvalidArgument, -1,
                    "duration is " + formatNumber(*in.durationS, 6) + " s; must be > 0");
    }
    if (VoidResult s = checkLimits(in); !s)
        return s;
    if (in.profile.kind == ProfileKind::Polynomial
        && (in.profile.order < 1 || in.profile.order > kMaxPolynomialOrder)) {
        return fail(ErrorCode::InvalidArgument, -1,
                    "polynomial order is " + std::to_string(in.profile.order) + "; must be 1.."
                        + std::to_string(kMaxPolynomialOrder));
    }
    if (VoidResult s = checkPositions(in); !s)
        return s;
    if (VoidResult s = checkBoundaryRates(in); !s)
        return s;
    return checkBoundaryFeasible(in);
}

} // namespace spoonbot
