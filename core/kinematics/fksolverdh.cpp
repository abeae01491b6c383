#include "kinematics/fksolverdh.h"

#include <cmath>

namespace spoonbot {

namespace {

// Below this distance from the base axis [mm] the tip has no outward direction of its own.
constexpr double kAxisToleranceMm = 1e-9;

} // namespace

FkSolverDh::FkSolverDh(const RobotModel &model)
{
    for (std::size_t i = 0; i < kJointCount; ++i) {
        const DhRow &row = model.dh[i];
        m_links[i] = Link{std::cos(degToRad(row.alphaDeg)), std::sin(degToRad(row.alphaDeg)), row.aMm, row.dMm,
                          degToRad(row.thetaOffsetDeg)};
    }
    // Tool axes: x = handle, z = bowl up-normal, y completes a right-handed frame.
    const ToolFrame &tool = model.tool;
    m_T_link5_tool.linear().col(0) = tool.forward;
    m_T_link5_tool.linear().col(1) = tool.upNormal.cross(tool.forward);
    m_T_link5_tool.linear().col(2) = tool.upNormal;
    m_T_link5_tool.translation() = tool.tipMm;
}

Eigen::Isometry3d FkSolverDh::linkTransform(int i, double qDeg) const
{
    const Link &l = m_links[static_cast<std::size_t>(i)];
    const double theta = degToRad(qDeg) + l.thetaOffsetRad;
    const double ct = std::cos(theta);
    const double st = std::sin(theta);
    Eigen::Isometry3d A;
    A.matrix() << ct, -st * l.cosAlpha, st * l.sinAlpha, l.aMm * ct,
                  st, ct * l.cosAlpha, -ct * l.sinAlpha, l.aMm * st,
                  0.0, l.sinAlpha, l.cosAlpha, l.dMm,
                  0.0, 0.0, 0.0, 1.0;
    return A;
}

void FkSolverDh::jntToFrames(const JointVector &qDeg, LinkFrames &T_base_link) const
{
    T_base_link[0] = Eigen::Isometry3d::Identity();
    for (int i = 0; i < kJointCount; ++i) {
        const auto at = static_cast<std::size_t>(i);
        T_base_link[at + 1] = T_base_link[at] * linkTransform(i, qDeg[i]);
    }
}

Eigen::Isometry3d FkSolverDh::jntToCart(const JointVector &qDeg) const
{
    Eigen::Isometry3d T_base_link = Eigen::Isometry3d::Identity();
    for (int i = 0; i < kJointCount; ++i)
        T_base_link = T_base_link * linkTransform(i, qDeg[i]);
    return T_base_link * m_T_link5_tool;
}

SpoonPose FkSolverDh::jntToSpoon(const JointVector &qDeg) const
{
    LinkFrames T_base_link;
    jntToFrames(qDeg, T_base_link);
    return spoonFromFrames(T_base_link);
}

SpoonPose FkSolverDh::spoonFromFrames(const LinkFrames &T_base_link) const
{
    SpoonPose pose;
    pose.T_base_tool = T_base_link[5] * m_T_link5_tool;
    pose.tipMm = pose.T_base_tool.translation();
    pose.upNormal = pose.T_base_tool.linear().col(2);

    // Outward = horizontal direction from the base axis to the tip; on the axis itself, the
    // direction joint 1 faces (x of frame 1).
    Eigen::Vector2d outward = pose.tipMm.head<2>();
    if (outward.norm() < kAxisToleranceMm)
        outward = T_base_link[1].linear().col(0).head<2>();
    outward.normalize();
    const Eigen::Vector3d forward = pose.T_base_tool.linear().col(0);
    pose.pitchDeg = radToDeg(std::atan2(forward.z(), forward.head<2>().dot(outward)));
    return pose;
}

} // namespace spoonbot
