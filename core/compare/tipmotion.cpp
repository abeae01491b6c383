#include "compare/tipmotion.h"

#include "cycle/planmetrics.h"

#include <algorithm>
#include <cmath>

namespace spoonbot {

namespace {

constexpr double kDifferenceStepS = 1e-3; //!< [s] as computePlanMetrics, so the ends agree with it

double angleDeg(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return radToDeg(std::atan2(a.cross(b).norm(), a.dot(b)));
}

} // namespace

TipMotionScanner::TipMotionScanner(const RobotModel &model) : m_fk(model) {}

void TipMotionScanner::add(const JointState &state)
{
    m_fk.jntToFrames(state.q, m_frames);
    const Eigen::Isometry3d T_base_tool = m_frames[kJointCount] * m_fk.T_link5_tool();
    // Joint i turns about z of frame i-1 through its origin; that origin moves with body i-1.
    Eigen::Vector3d omega = Eigen::Vector3d::Zero();   // [rad/s] of the body after joint i
    Eigen::Vector3d alpha = Eigen::Vector3d::Zero();   // [rad/s^2]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero(); // [mm/s] of the joint's origin
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();    // [mm/s^2]
    for (int i = 0; i < kJointCount; ++i) {
        const auto u = static_cast<std::size_t>(i);
        const Eigen::Vector3d axis = m_frames[u].linear().col(2);
        const Eigen::Vector3d next =
            i + 1 < kJointCount ? Eigen::Vector3d(m_frames[u + 1].translation()) : Eigen::Vector3d(T_base_tool.translation());
        const Eigen::Vector3d r = next - m_frames[u].translation();
        const double rate = degToRad(state.v[i]);
        alpha += degToRad(state.a[i]) * axis + rate * omega.cross(axis);
        omega += rate * axis;
        velocity += omega.cross(r);
        accel += alpha.cross(r) + omega.cross(omega.cross(r));
    }
    fold(T_base_tool.linear().col(2), velocity, accel);
}

void TipMotionScanner::addHoldStep(const JointPlan &plan, double tS)
{
    const double h = kDifferenceStepS;
    const SpoonPose pose = m_fk.jntToSpoon(plan.at(tS).q);
    const Eigen::Vector3d before = m_fk.jntToSpoon(plan.at(tS - h).q).tipMm;
    const Eigen::Vector3d after = m_fk.jntToSpoon(plan.at(tS + h).q).tipMm;
    fold(pose.upNormal, (after - before) / (2.0 * h), (after - 2.0 * pose.tipMm + before) / (h * h));
}

void TipMotionScanner::fold(const Eigen::Vector3d &upNormal, const Eigen::Vector3d &velocityMmS,
                            const Eigen::Vector3d &accelMmS2)
{
    const Eigen::Vector3d specificGravityMmS2(0.0, 0.0, kGravityMS2 * 1000.0);
    m_peaks.maxTipSpeedMmS = std::max(m_peaks.maxTipSpeedMmS, velocityMmS.norm());
    m_peaks.maxTiltDeg = std::max(m_peaks.maxTiltDeg, angleDeg(upNormal, Eigen::Vector3d::UnitZ()));
    m_peaks.maxSpillAngleDeg =
        std::max(m_peaks.maxSpillAngleDeg, angleDeg(upNormal, accelMmS2 + specificGravityMmS2));
}

} // namespace spoonbot
