#include "kinematics/jacobiansolverdh.h"

namespace spoonbot {

void JacobianSolverDh::jntToJac(const JointVector &qDeg, SpoonJacobian &J_base_tip) const
{
    LinkFrames T_base_link;
    m_fk.jntToFrames(qDeg, T_base_link);
    framesToJac(T_base_link, J_base_tip);
}

void JacobianSolverDh::framesToJac(const LinkFrames &T_base_link, SpoonJacobian &J_base_tip) const
{
    const Eigen::Vector3d p_base_tip = T_base_link[5] * m_fk.T_link5_tool().translation();
    for (int i = 0; i < kJointCount; ++i) {
        // Joint i turns about z of frame i (0-based: the frame before its link).
        const Eigen::Isometry3d &T_base_axis = T_base_link[static_cast<std::size_t>(i)];
        const Eigen::Vector3d z = T_base_axis.linear().col(2);
        J_base_tip.col(i).head<3>() = z.cross(p_base_tip - T_base_axis.translation());
        J_base_tip.col(i).tail<3>() = z;
    }
}

} // namespace spoonbot
