#pragma once
// Which shape a single-segment trajectory has: a polynomial of some order (linear,
// parabolic, cubic ... are named orders) or one of the blended/jerk-limited shapes.

#include "common/error.h"

#include <string>

namespace spoonbot {

//! Highest polynomial order the planner solves (16 coefficients, fixed storage).
inline constexpr int kMaxPolynomialOrder = 15;

enum class ProfileKind {
    Polynomial, //!< order 1 = linear, 2 = parabolic (paper), 3 cubic, 5 quintic, 7 septic, 9 nonic
    Lspb,       //!< linear segment with parabolic blends: "trapezoidal", the velocity's shape
    Cycloidal,  //!< s = tau - sin(2 pi tau) / (2 pi)
    SCurve,     //!< time-optimal jerk-limited, per joint (7 phases of constant jerk, otgplanner.h)
};

struct ProfileSpec
{
    ProfileKind kind = ProfileKind::Polynomial;
    int order = 5; //!< polynomial order, 1..kMaxPolynomialOrder; ignored by other kinds

    bool operator==(const ProfileSpec &o) const
    {
        return kind == o.kind && (kind != ProfileKind::Polynomial || order == o.order);
    }
    bool operator!=(const ProfileSpec &o) const { return !(*this == o); }
};

//! "linear", "parabolic", "cubic", "quintic", "septic", "nonic", "poly:N", "trapezoidal"
//! (or "lspb"), "cycloidal", "scurve"; anything else is InvalidArgument naming the accepted names.
Result<ProfileSpec> parseProfile(const std::string &name);

//! Canonical name: named orders print by name ("septic"), others as "poly:N"; LSPB as
//! "trapezoidal", the name people use for it.
std::string toString(const ProfileSpec &profile);

//! Boundary derivatives a polynomial of `order` fixes at the start: 0..k (count k+1).
//! Odd order 2k+1 fixes 0..k at both ends; even order 2k fixes 0..k at the start and
//! 0..k-1 at the end.
int startConditionCount(int order);
//! Boundary derivatives a polynomial of `order` fixes at the end (see startConditionCount).
int endConditionCount(int order);

//! "poly:2 leaves the end velocity free" for an even-order polynomial (its end fixes one
//! derivative fewer than its start), else empty.
std::string freeEndCondition(const ProfileSpec &profile);

//! How many rate limits (1 = velocity, 2 = + acceleration, 3 = + jerk) the profile can
//! honour. A profile whose m-th derivative may jump at an end (or at a blend) has an
//! unbounded (m+1)-th derivative there, so limits from m+1 on cannot apply to it: linear
//! and parabolic bound only velocity, cubic and LSPB velocity and acceleration, the rest all
//! three. Duration-from-limits uses only these; metrics list the unbounded ones.
int boundedRateCount(const ProfileSpec &profile);

} // namespace spoonbot
