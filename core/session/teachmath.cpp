#include "session/teachmath.h"

#include "cycle/feedingcycle.h"
#include "kinematics/fksolverdh.h"
#include "kinematics/iksolverspoonsearch.h"

#include <cmath>
#include <sstream>

namespace spoonbot::session {

namespace {

VoidResult withinLimits(const RobotModel &model, const JointVector &qDeg, const std::string &pose)
{
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = model.limits[static_cast<std::size_t>(j)];
        if (!(qDeg[j] >= l.minDeg && qDeg[j] <= l.maxDeg)) {
            std::ostringstream text;
            text << pose << ": joint " << j + 1 << " is " << qDeg[j] << " deg; its range is " << l.minDeg << " to "
                 << l.maxDeg << " deg";
            return Error{ErrorCode::JointLimit, text.str(), j};
        }
    }
    return Done{};
}

} // namespace

Eigen::Vector3d jogStepMm(JogDirection direction, const Eigen::Vector3d &tipMm, double stepMm)
{
    Eigen::Vector3d outward(tipMm.x(), tipMm.y(), 0.0);
    if (outward.norm() < 1e-9)
        outward = Eigen::Vector3d::UnitX(); // on the axis any horizontal direction will do
    outward.normalize();
    const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(outward);
    switch (direction) {
    case JogDirection::Up: return stepMm * Eigen::Vector3d::UnitZ();
    case JogDirection::Down: return -stepMm * Eigen::Vector3d::UnitZ();
    case JogDirection::Left: return stepMm * left;
    case JogDirection::Right: return -stepMm * left;
    case JogDirection::Away: return stepMm * outward;
    case JogDirection::Toward: return -stepMm * outward;
    }
    return Eigen::Vector3d::Zero();
}

Result<JointVector> jogSpoon(const RobotModel &model, const JointVector &fromDeg, JogDirection direction, double stepMm)
{
    const SpoonPose pose = FkSolverDh(model).jntToSpoon(fromDeg);
    const double levelPitchDeg = std::abs(pose.pitchDeg) > 90.0 ? 180.0 : 0.0;
    IkSolverSpoonSearch ik(model);
    return ik.cartToJnt(SpoonTarget{pose.tipMm + jogStepMm(direction, pose.tipMm, stepMm), levelPitchDeg}, fromDeg);
}

VoidResult validateProfile(const RobotModel &model, const UserProfile &profile)
{
    if (profile.homeDeg) {
        if (VoidResult s = withinLimits(model, *profile.homeDeg, "home"); !s)
            return s;
    }
    if (profile.mouthDeg) {
        if (VoidResult s = withinLimits(model, *profile.mouthDeg, "mouth"); !s)
            return s;
    }
    if (profile.restDeg) {
        if (VoidResult s = withinLimits(model, *profile.restDeg, "rest"); !s)
            return s;
    }
    for (int b = 0; b < kBowlCount; ++b) {
        if (!profile.bowlTaught(b))
            continue;
        const std::string name = "bowl " + std::to_string(b + 1);
        if (VoidResult s = withinLimits(model, *profile.bowls[static_cast<std::size_t>(b)].above.jointsDeg, name); !s)
            return s;
    }
    if (!profile.canFeed())
        return Done{};
    FeedingCyclePlanner planner(model);
    for (int b = 0; b < kBowlCount; ++b) {
        if (!profile.bowlTaught(b))
            continue;
        Result<CycleRequest> request = toCycleRequest(profile, b);
        Result<FeedingPlan> plan = planner.plan(request->poses, request->parameters);
        if (!plan) {
            return Error{plan.error().code, "the cycle to bowl " + std::to_string(b + 1) + " does not plan: "
                                                + plan.error().message, plan.error().joint};
        }
    }
    return Done{};
}

} // namespace spoonbot::session
