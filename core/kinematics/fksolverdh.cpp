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

void FkSolverDh::jntToFrames(const JointVector &qDeg, LinkFrames &T_base_link) const
{
    T_base_link[0] = Eigen::Isometry3d::Identity();
    for (int i = 0; i < kJointCount; ++i) {
        const Link &l = m_links[static_cast<std::size_t>(i)];
        const double theta = degToRad(qDeg[i]) + l.thetaOffsetRad;
        const double ct = std::cos(theta);
        const double st = std::sin(theta);
        const auto at = static_cast<std::size_t>(i);
        const auto R = T_base_link[at].linear();
        // T * Rz(theta) Tz(d) Tx(a) Rx(alpha) column by column: 30 multiplications instead of a
        // general 4x4 product, and this runs several times per IK step.
        const Eigen::Vector3d x = ct * R.col(0) + st * R.col(1);
        const Eigen::Vector3d y = ct * R.col(1) - st * R.col(0);
        const Eigen::Vector3d z = R.col(2);
        Eigen::Isometry3d &next = T_base_link[at + 1];
        next.linear().col(0) = x;
        next.linear().col(1) = l.cosAlpha * y + l.sinAlpha * z;
        next.linear().col(2) = l.cosAlpha * z - l.sinAlpha * y;
        next.translation() = T_base_link[at].translation() + l.aMm * x + l.dMm * z;
        next.makeAffine();
    }
}

Eigen::Isometry3d FkSolverDh::jntToCart(const JointVector &qDeg) const
{
    return jntToSpoon(qDeg).T_base_tool;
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
    const Eigen::Isometry3d &T_base_link5 = T_base_link[5];
    pose.T_base_tool.linear().noalias() = T_base_link5.linear() * m_T_link5_tool.linear();
    pose.T_base_tool.translation() = T_base_link5 * m_T_link5_tool.translation();
    pose.T_base_tool.makeAffine();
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
