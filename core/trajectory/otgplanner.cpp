#include "trajectory/otgplanner.h"

#include "trajectory/durationset.h"
#include "trajectory/otgvalidation.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace spoonbot {

namespace {

struct JointPaths
{
    ExtremalPath farthest;
    ExtremalPath least;
    double distanceDeg;
};

JointPaths pathsOf(const OtgJointInput &j)
{
    const double v0 = j.start.velocityDegS;
    const double a0 = j.start.accelDegS2;
    return JointPaths{ExtremalPath(j.limits, v0, a0, j.goalVelocityDegS, +1),
                      ExtremalPath(j.limits, v0, a0, j.goalVelocityDegS, -1), j.goalDeg - j.start.positionDeg};
}

//! The profile of exactly durationS that travels the joint's distance.
JerkProfile profileFor(const JointPaths &p, double durationS, const JerkState &start)
{
    const double far = p.farthest.distanceDeg(durationS);
    const double near = p.least.distanceDeg(durationS);
    const double span = far - near;
    const double weight = span > 0.0 ? std::clamp((p.distanceDeg - near) / span, 0.0, 1.0) : 1.0;
    // An end within rounding of the distance is that extremal profile itself (7 phases).
    const double tolerance = 1e-13 * std::max(std::abs(far), std::abs(near));
    JerkProfile shape;
    if (std::abs(far - p.distanceDeg) <= tolerance || weight == 1.0)
        shape = p.farthest.profile(durationS);
    else if (std::abs(near - p.distanceDeg) <= tolerance || weight == 0.0)
        shape = p.least.profile(durationS);
    else
        shape = JerkProfile::blend(p.least.profile(durationS), p.farthest.profile(durationS), weight);
    JerkProfile out(start);
    for (int i = 0; i < shape.phaseCount(); ++i)
        out.append(shape.phase(i).durationS, shape.phase(i).jerkDegS3);
    return out;
}

//! {make(0), ..., make(kJointCount - 1)} for types without a default constructor.
template <typename Make, std::size_t... I>
auto perJoint(Make &&make, std::index_sequence<I...>)
{
    return std::array<decltype(make(std::size_t{0})), sizeof...(I)>{make(I)...};
}
template <typename Make>
auto perJoint(Make &&make)
{
    return perJoint(make, std::make_index_sequence<kJointCount>{});
}

} // namespace

Result<OtgTrajectory> planOtg(const OtgInput &input)
{
    const VoidResult valid = validateOtgInput(input);
    if (!valid)
        return valid.error();
    const auto paths = perJoint([&](std::size_t i) { return pathsOf(input.joints[i]); });
    const auto sets = perJoint([&](std::size_t i) {
        return DurationSet(paths[i].farthest, paths[i].least, paths[i].distanceDeg);
    });
    double t = 0.0;
    int limiting = 0;
    for (int i = 0; i < kJointCount; ++i) {
        if (sets[static_cast<std::size_t>(i)].minimumS() > t) {
            t = sets[static_cast<std::size_t>(i)].minimumS();
            limiting = i;
        }
    }
    // Step out of blocked intervals until every joint accepts t (each step only grows t).
    for (bool moved = true; moved;) {
        moved = false;
        for (int i = 0; i < kJointCount; ++i) {
            const double next = sets[static_cast<std::size_t>(i)].earliestFrom(t);
            if (next > t) {
                t = next;
                limiting = i;
                moved = true;
            }
        }
    }
    std::array<JerkProfile, kJointCount> profiles{};
    for (int i = 0; i < kJointCount; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        profiles[k] = profileFor(paths[k], t, input.joints[k].start);
    }
    return OtgTrajectory(profiles, t, limiting);
}

} // namespace spoonbot
