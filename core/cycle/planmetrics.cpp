#include "cycle/planmetrics.h"

#include "cycle/motionpeaks.h"
#include "cycle/planlimits.h"
#include "kinematics/fksolverdh.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

namespace {

constexpr double kDifferenceStepS = 1e-3; //!< [s] central-difference step of the tip acceleration

double angleDeg(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

void addJoinJumps(const JointPlan &plan, PlanMetrics &m)
{
    const auto &segments = plan.segments();
    for (std::size_t k = 0; k + 1 < segments.size(); ++k) {
        const JointState end = motionAt(segments[k].motion, segments[k].durationS);
        const JointState start = motionAt(segments[k + 1].motion, 0.0);
        m.maxVelocityJumpDegS = std::max(m.maxVelocityJumpDegS, (end.v - start.v).cwiseAbs().maxCoeff());
        m.maxAccelJumpDegS2 = std::max(m.maxAccelJumpDegS2, (end.a - start.a).cwiseAbs().maxCoeff());
    }
}

void addJointPeaks(const JointPlan &plan, PlanMetrics &m)
{
    for (const PlanSegment &segment : plan.segments()) {
        const MotionPeaks p = scanMotionPeaks(segment.motion);
        for (int j = 0; j < kJointCount; ++j) {
            const auto u = static_cast<std::size_t>(j);
            m.peakVelocityDegS[j] = std::max(m.peakVelocityDegS[j], p.velocity[u].value);
            m.peakAccelDegS2[j] = std::max(m.peakAccelDegS2[j], p.acceleration[u].value);
            m.peakJerkDegS3[j] = std::max(m.peakJerkDegS3[j], p.jerk[u].value);
        }
    }
}

} // namespace

PlanMetrics computePlanMetrics(const JointPlan &plan, const RobotModel &model, double rateHz)
{
    PlanMetrics m;
    m.durationS = plan.durationS();
    if (plan.empty())
        return m;
    addJoinJumps(plan, m);
    addJointPeaks(plan, m);
    m.violations = findLimitViolations(plan, model.limits);

    const std::vector<PhaseSpan> spans = plan.phases();
    for (const PhaseSpan &span : spans) {
        PhaseMetrics pm;
        pm.phase = span.phase;
        pm.durationS = span.durationS;
        pm.carrying = plan.segments()[static_cast<std::size_t>(plan.segmentIndexAt(span.startS))].carrying;
        m.phases.push_back(pm);
    }

    const FkSolverDh fk(model);
    const Eigen::Vector3d specificGravityMmS2(0.0, 0.0, kGravityMS2 * 1000.0);
    const double h = kDifferenceStepS;
    std::size_t phase = 0;
    const auto count = static_cast<std::size_t>(std::ceil(m.durationS * rateHz));
    for (std::size_t k = 0; k <= count; ++k) {
        const double tS = std::min(m.durationS, static_cast<double>(k) / rateHz);
        while (phase + 1 < spans.size() && tS >= spans[phase + 1].startS)
            ++phase;
        const SpoonPose pose = fk.jntToSpoon(plan.at(tS).q);
        const Eigen::Vector3d before = fk.jntToSpoon(plan.at(tS - h).q).tipMm;
        const Eigen::Vector3d after = fk.jntToSpoon(plan.at(tS + h).q).tipMm;
        const double speed = (after - before).norm() / (2.0 * h);
        const Eigen::Vector3d accel = (after - 2.0 * pose.tipMm + before) / (h * h);
        const double tilt = angleDeg(pose.upNormal, Eigen::Vector3d::UnitZ());
        const double spill = angleDeg(pose.upNormal, accel + specificGravityMmS2);

        PhaseMetrics &pm = m.phases[phase];
        pm.maxTipSpeedMmS = std::max(pm.maxTipSpeedMmS, speed);
        pm.maxTipAccelMmS2 = std::max(pm.maxTipAccelMmS2, accel.norm());
        pm.maxTiltDeg = std::max(pm.maxTiltDeg, tilt);
        pm.maxSpillAngleDeg = std::max(pm.maxSpillAngleDeg, spill);
        m.maxTipSpeedMmS = std::max(m.maxTipSpeedMmS, speed);
        m.maxTipAccelMmS2 = std::max(m.maxTipAccelMmS2, accel.norm());
        if (pm.carrying) {
            m.maxTiltDeg = std::max(m.maxTiltDeg, tilt);
            m.maxSpillAngleDeg = std::max(m.maxSpillAngleDeg, spill);
        }
    }
    return m;
}

} // namespace spoonbot
