#include "trajectory/planner.h"

#include "trajectory/durationsearch.h"
#include "trajectory/inputvalidation.h"
#include "trajectory/jerkshape.h"
#include "trajectory/otgplanner.h"
#include "trajectory/polynomialbasis.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

namespace {

//! max over the joints of |Delta| / limit for velocity, acceleration and jerk.
struct LimitScales
{
    double kvS = 0.0;  //!< [s]
    double kaS2 = 0.0; //!< [s^2]
    double kjS3 = 0.0; //!< [s^3]
};

LimitScales limitScales(const TrajectoryInput &in)
{
    LimitScales k;
    for (int i = 0; i < kJointCount; ++i) {
        const double delta = std::abs(in.goalDeg[i] - in.startDeg[i]);
        const JointLimits &l = in.limits[static_cast<std::size_t>(i)];
        k.kvS = std::max(k.kvS, delta / l.maxVelocityDegS);
        k.kaS2 = std::max(k.kaS2, delta / l.maxAccelDegS2);
        k.kjS3 = std::max(k.kjS3, delta / l.maxJerkDegS3);
    }
    return k;
}

//! Rest-to-rest shapes peak at factor * Delta / T^m, so each bounded rate gives a bound on T.
double scaledMinimumS(const LimitScales &k, double velocityFactor, double accelFactor, double jerkFactor,
                      int boundedRates)
{
    double t = velocityFactor * k.kvS;
    if (boundedRates >= 2)
        t = std::max(t, std::sqrt(accelFactor * k.kaS2));
    if (boundedRates >= 3)
        t = std::max(t, std::cbrt(jerkFactor * k.kjS3));
    return t;
}

Result<double> minimumDurationS(const TrajectoryInput &in, const LimitScales &k, const NormalisedShape &shaped)
{
    const int rates = boundedRateCount(in.profile);
    switch (in.profile.kind) {
    case ProfileKind::SCurve: // planned by planSCurve, never here
    case ProfileKind::Lspb: return shaped.minDurationS;
    case ProfileKind::Cycloidal: return scaledMinimumS(k, 2.0, 2.0 * kPi, 4.0 * kPi * kPi, rates);
    case ProfileKind::Polynomial: break;
    }
    if (!in.boundary.isRest())
        return searchMinimumDurationS(in);
    const RestPeakFactors &f = PolynomialBasis::instance().restPeaks(in.profile.order);
    return scaledMinimumS(k, f.velocity, f.acceleration, f.jerk, rates);
}

//! The S-curve's per-joint time-optimal plan: each joint's own limits, v0, a0 and vf.
OtgInput otgInputOf(const TrajectoryInput &in)
{
    OtgInput out;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = in.limits[static_cast<std::size_t>(i)];
        out.joints[static_cast<std::size_t>(i)] =
            OtgJointInput{JerkLimits{l.maxVelocityDegS, l.maxAccelDegS2, l.maxJerkDegS3},
                          JerkState{in.startDeg[i], in.boundary.v0[i], in.boundary.a0[i]}, in.goalDeg[i], in.boundary.vf[i]};
    }
    return out;
}

//! Time-optimal per joint, all ending together. A rest-to-rest move of a given (or of the
//! shortest plannable) duration runs the same paths slower or faster: the peaks scale as
//! (Tmin / T)^m, and a too short duration shows its violations in computeMetrics().
Result<Trajectory> planSCurve(const TrajectoryInput &input)
{
    const Result<OtgTrajectory> fastest = planOtg(otgInputOf(input));
    if (!fastest)
        return fastest.error();
    if (!input.boundary.isRest())
        return Trajectory(input, *fastest); // validation refused a given duration
    const double minimumS = fastest->durationS();
    const double durationS = input.durationS ? *input.durationS : std::max(minimumS, kMinPlanDurationS);
    const double factor = minimumS > 0.0 ? durationS / minimumS : 1.0;
    std::array<JerkProfile, kJointCount> scaled{};
    for (int i = 0; i < kJointCount; ++i)
        scaled[static_cast<std::size_t>(i)] = fastest->joint(i).timeScaled(factor);
    return Trajectory(input, OtgTrajectory(scaled, durationS, fastest->limitingJoint()));
}

} // namespace

Result<Trajectory> planTrajectory(const TrajectoryInput &input)
{
    if (VoidResult valid = validateInput(input); !valid)
        return valid.error();
    const LimitScales k = limitScales(input);
    NormalisedShape shaped;
    if (input.profile.kind == ProfileKind::Lspb)
        shaped = lspbForLimits(k.kvS, k.kaS2);

    if (input.profile.kind == ProfileKind::SCurve)
        return planSCurve(input);
    double durationS = 0.0;
    if (input.durationS) {
        durationS = *input.durationS;
    } else {
        const Result<double> minimum = minimumDurationS(input, k, shaped);
        if (!minimum)
            return minimum.error();
        durationS = std::max(*minimum, kMinPlanDurationS);
    }
    return Trajectory(input, durationS, shaped.shape);
}

} // namespace spoonbot
