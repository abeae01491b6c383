#include "kinematics/iksolverspoonsearch.h"

#include "common/numberformat.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace spoonbot {

namespace {

constexpr double kTwoPi = 2.0 * kPi;
constexpr double kAxisToleranceMm = 1e-9;  //!< [mm] closer to the base axis, joint 1 is free
constexpr double kReachToleranceMm = 1e-9; //!< [mm] round-off allowed at full stretch
constexpr double kExact = 1e-12; //!< for "is this DH field exactly 0 / +-1"

//! Computed values in messages: 9 digits hide the round-off of the degree conversions.
std::string shown(double value)
{
    return formatNumber(value, 9);
}

std::string tipText(const SpoonTarget &t)
{
    return "(" + shown(t.tipMm.x()) + ", " + shown(t.tipMm.y()) + ", " + shown(t.tipMm.z())
           + ") mm at pitch " + shown(t.pitchDeg) + " deg";
}

std::string limitsText(double loRad, double hiRad)
{
    return "[" + shown(radToDeg(loRad)) + ", " + shown(radToDeg(hiRad)) + "] deg";
}

} // namespace

IkSolverSpoonSearch::IkSolverSpoonSearch(const RobotModel &model) : m_fk(model), m_modelStatus(checkModel(model))
{
    for (std::size_t k = 0; k < 4; ++k) {
        const std::size_t j = k + 1;
        m_chain.linkMm[k] = model.dh[j].aMm;
        m_chain.offsetRad[k] = degToRad(model.dh[j].thetaOffsetDeg);
        m_chain.minRad[k] = degToRad(model.limits[j].minDeg);
        m_chain.maxRad[k] = degToRad(model.limits[j].maxDeg);
        const double range = m_chain.maxRad[k] - m_chain.minRad[k];
        m_chain.weight[k] = 1.0 / (range * range);
    }
    m_q1MinRad = degToRad(model.limits[0].minDeg);
    m_q1MaxRad = degToRad(model.limits[0].maxDeg);
    m_q1OffsetRad = degToRad(model.dh[0].thetaOffsetDeg);
    m_q1Weight = 1.0 / ((m_q1MaxRad - m_q1MinRad) * (m_q1MaxRad - m_q1MinRad));
    m_a1Mm = model.dh[0].aMm;
    m_d1Mm = model.dh[0].dMm;
    m_planeSign = model.dh[0].alphaDeg < 0.0 ? -1.0 : 1.0;
    m_toolXMm = model.tool.tipMm.x();
    m_toolYMm = model.tool.tipMm.y();
    m_toolAngleRad = std::atan2(model.tool.forward.y(), model.tool.forward.x());
    const double a2 = m_chain.linkMm[0], a3 = m_chain.linkMm[1], a4 = m_chain.linkMm[2];
    m_reachMaxMm = a2 + a3 + a4;
    m_reachMinMm = std::max(0.0, 2.0 * std::max({a2, a3, a4}) - m_reachMaxMm);
    m_midRad[0] = 0.5 * (m_q1MinRad + m_q1MaxRad);
    for (std::size_t k = 0; k < 4; ++k)
        m_midRad[k + 1] = 0.5 * (m_chain.minRad[k] + m_chain.maxRad[k]);
}

VoidResult IkSolverSpoonSearch::checkModel(const RobotModel &model) const
{
    auto unsupported = [](const std::string &field, double value, const char *unit, const char *need) {
        return Error{ErrorCode::InvalidArgument,
                     field + " is " + formatNumber(value) + " " + unit + "; the spoon IK needs " + need};
    };
    if (std::abs(std::abs(model.dh[0].alphaDeg) - 90.0) > kExact)
        return unsupported("joints[0].dh.alpha_deg", model.dh[0].alphaDeg, "deg", "+-90 (a vertical arm plane)");
    for (std::size_t j = 1; j < kJointCount; ++j) {
        const std::string path = "joints[" + std::to_string(j) + "].dh.";
        if (std::abs(model.dh[j].alphaDeg) > kExact)
            return unsupported(path + "alpha_deg", model.dh[j].alphaDeg, "deg", "0 (parallel pitch axes)");
        if (std::abs(model.dh[j].dMm) > kExact)
            return unsupported(path + "d_mm", model.dh[j].dMm, "mm", "0 (links in one plane)");
        if (!(model.dh[j].aMm > 0.0))
            return unsupported(path + "a_mm", model.dh[j].aMm, "mm", "> 0");
    }
    if (std::abs(model.tool.tipMm.z()) > kExact)
        return unsupported("tool.tip_mm[2]", model.tool.tipMm.z(), "mm", "0 (spoon in the arm's plane)");
    if (std::abs(model.tool.forward.z()) > kExact)
        return unsupported("tool.forward[2]", model.tool.forward.z(), "", "0 (handle in the arm's plane)");
    return Done{};
}

PlanarGoal IkSolverSpoonSearch::planarGoal(double sigma, double radialMm, const SpoonTarget &target,
                                           double pitchRad) const
{
    // Frame 1 plane: x = outward of joint 1, y = base z times m_planeSign. Tip at sigma * r.
    const double tipX = sigma * radialMm - m_a1Mm;
    const double tipY = m_planeSign * (target.tipMm.z() - m_d1Mm);
    const double handleRad = std::atan2(m_planeSign * std::sin(pitchRad), sigma * std::cos(pitchRad));
    PlanarGoal g;
    g.phi5Rad = handleRad - m_toolAngleRad;
    const double c5 = std::cos(g.phi5Rad), s5 = std::sin(g.phi5Rad);
    const double a5 = m_chain.linkMm[3];
    g.wristXMm = tipX - (c5 * m_toolXMm - s5 * m_toolYMm) - a5 * c5;
    g.wristYMm = tipY - (s5 * m_toolXMm + c5 * m_toolYMm) - a5 * s5;
    return g;
}

double IkSolverSpoonSearch::wristExcessMm(const PlanarGoal &goal) const
{
    const double d = std::hypot(goal.wristXMm, goal.wristYMm);
    return std::max(d - m_reachMaxMm, m_reachMinMm - d);
}


Error IkSolverSpoonSearch::jointLimitError(const SpoonTarget &target) const
{
    const PlanarSample &s = m_leastInfeasible;
    if (!std::isfinite(s.marginRad)) // no lambda keeps joint 5 in range within two-link reach
        return Error{ErrorCode::JointLimit, "target " + tipText(target)
                                                + " is reachable only outside the joint 5 limit; limits are "
                                                + limitsText(m_chain.minRad[3], m_chain.maxRad[3]),
                     4};
    const auto k = static_cast<std::size_t>(s.limitingJoint);
    const double lo = m_chain.minRad[k], hi = m_chain.maxRad[k];
    // Show the out-of-range angle on the side of the nearer limit.
    const double q = s.qRad[k] - hi < lo + kTwoPi - s.qRad[k] ? s.qRad[k] : s.qRad[k] - kTwoPi;
    const int joint = s.limitingJoint + 1;
    return Error{ErrorCode::JointLimit,
                 "target " + tipText(target) + " is reachable only outside the joint " + std::to_string(joint + 1)
                     + " limit: the nearest solution has joint " + std::to_string(joint + 1) + " at "
                     + shown(radToDeg(q)) + " deg; limits are " + limitsText(lo, hi),
                 joint};
}

Result<JointVector> IkSolverSpoonSearch::cartToJnt(const SpoonTarget &target, const std::optional<JointVector> &seedDeg)
{
    m_diagnostics = IkDiagnostics{};
    m_leastInfeasible = PlanarSample{};
    m_leastInfeasible.marginRad = -std::numeric_limits<double>::infinity();
    if (!m_modelStatus)
        return m_modelStatus.error();
    if (!target.tipMm.allFinite() || !std::isfinite(target.pitchDeg))
        return Error{ErrorCode::InvalidArgument, "IK target " + tipText(target) + " is not finite"};
    std::array<double, kJointCount> seedRad = m_midRad;
    if (seedDeg) {
        for (int i = 0; i < kJointCount; ++i) {
            if (!std::isfinite((*seedDeg)[i]))
                return Error{ErrorCode::InvalidArgument, "IK seed of joint " + std::to_string(i + 1) + " is "
                                                             + shown((*seedDeg)[i]) + " deg; must be finite",
                             i};
            seedRad[static_cast<std::size_t>(i)] = degToRad((*seedDeg)[i]);
        }
    }
    const double pitchRad = degToRad(target.pitchDeg);
    const double radialMm = std::hypot(target.tipMm.x(), target.tipMm.y());
    const bool onAxis = radialMm < kAxisToleranceMm;

    // Joint 1 faces the target (sigma = +1) or turns its back to it and reaches over (-1).
    struct Choice
    {
        double q1Rad = 0.0;
        double sigma = 1.0;
        double cost = 0.0;
    };
    std::array<Choice, 4> choices;
    int count = 0;
    if (onAxis) {
        choices[count++].q1Rad = std::clamp(seedRad[0], m_q1MinRad, m_q1MaxRad);
    } else {
        const double facing = std::atan2(target.tipMm.y(), target.tipMm.x()) - m_q1OffsetRad;
        const int kLo = static_cast<int>(std::ceil((m_q1MinRad - facing) / kPi));
        const int kHi = static_cast<int>(std::floor((m_q1MaxRad - facing) / kPi));
        for (int k = kLo; k <= kHi && count < 4; ++k)
            choices[static_cast<std::size_t>(count++)] = {facing + k * kPi, k % 2 == 0 ? 1.0 : -1.0, 0.0};
    }
    for (int i = 0; i < count; ++i) {
        Choice &c = choices[static_cast<std::size_t>(i)];
        c.cost = m_q1Weight * (c.q1Rad - seedRad[0]) * (c.q1Rad - seedRad[0]);
    }
    std::sort(choices.begin(), choices.begin() + count, [](const Choice &a, const Choice &b) { return a.cost < b.cost; });

    const PlanarGoal facingGoal = planarGoal(1.0, radialMm, target, pitchRad);
    const PlanarGoal behindGoal = planarGoal(-1.0, radialMm, target, pitchRad);
    const double excessFacing = wristExcessMm(facingGoal);
    const double excessBehind = onAxis ? excessFacing : wristExcessMm(behindGoal);
    const double excess = std::min(excessFacing, excessBehind);
    if (excess > kReachToleranceMm) {
        const PlanarGoal &nearer = excessFacing <= excessBehind ? facingGoal : behindGoal;
        const bool tooFar = std::hypot(nearer.wristXMm, nearer.wristYMm) > m_reachMaxMm;
        return Error{ErrorCode::OutOfReach, "target " + tipText(target) + " is " + shown(excess) + " mm "
                                                + (tooFar ? "beyond reach" : "inside the arm's minimum reach")};
    }

    std::array<double, 4> planarSeed{};
    std::copy(seedRad.begin() + 1, seedRad.end(), planarSeed.begin());
    Best best;
    bool anyReachable = false;
    for (int i = 0; i < count; ++i) {
        const Choice &c = choices[static_cast<std::size_t>(i)];
        PlanarGoal goal = c.sigma > 0.0 ? facingGoal : behindGoal;
        if (wristExcessMm(goal) > kReachToleranceMm)
            continue;
        anyReachable = true;
        if (best.found && c.cost >= best.cost)
            continue; // joint 1 alone already costs more than the best answer
        goal.seedRad = planarSeed;
        searchPlane(goal, c.q1Rad, c.cost, best);
    }
    if (!anyReachable) {
        const double needRad = std::atan2(target.tipMm.y(), target.tipMm.x()) - m_q1OffsetRad
                               + (excessFacing <= kReachToleranceMm ? 0.0 : kPi);
        const double nearestRad = wrapFrom(needRad, 0.5 * (m_q1MinRad + m_q1MaxRad) - kPi);
        return Error{ErrorCode::JointLimit, "target " + tipText(target) + " needs joint 1 at "
                                                + shown(radToDeg(nearestRad)) + " deg; limits are "
                                                + limitsText(m_q1MinRad, m_q1MaxRad),
                     0};
    }
    if (!best.found)
        return jointLimitError(target);

    JointVector qDeg;
    qDeg[0] = radToDeg(best.q1Rad);
    for (int k = 0; k < 4; ++k)
        qDeg[k + 1] = radToDeg(best.sample.qRad[static_cast<std::size_t>(k)]);
    m_diagnostics.cost = best.cost;

    const SpoonPose pose = m_fk.jntToSpoon(qDeg);
    m_diagnostics.residualMm = (pose.tipMm - target.tipMm).norm();
    m_diagnostics.residualPitchDeg = std::abs(std::remainder(pose.pitchDeg - target.pitchDeg, 360.0));
    if (!(m_diagnostics.residualMm <= kResidualToleranceMm && m_diagnostics.residualPitchDeg <= kResidualToleranceDeg))
        return Error{ErrorCode::Singular, "target " + tipText(target) + ": the solution misses by "
                                              + shown(m_diagnostics.residualMm) + " mm and "
                                              + shown(m_diagnostics.residualPitchDeg)
                                              + " deg (numerically singular configuration)"};
    return qDeg;
}

} // namespace spoonbot
