#pragma once
// Forward kinematics by the standard DH product (paper eq. 9): A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).

#include "common/types.h"
#include "kinematics/spoonpose.h"
#include "robot/robotmodel.h"

#include <Eigen/Geometry>

#include <array>

namespace spoonbot {

class FkSolverDh
{
public:
    explicit FkSolverDh(const RobotModel &model);

    //! Every link frame, for drawing the arm. Joint angles [deg].
    void jntToFrames(const JointVector &qDeg, LinkFrames &T_base_link) const;
    //! The spoon tool frame T_base_tool (tip [mm]). Joint angles [deg].
    Eigen::Isometry3d jntToCart(const JointVector &qDeg) const;
    //! Tip, rotation, pitch and up-normal of the spoon. Joint angles [deg].
    SpoonPose jntToSpoon(const JointVector &qDeg) const;
    //! The spoon pose from frames already computed by jntToFrames().
    SpoonPose spoonFromFrames(const LinkFrames &T_base_link) const;

    //! Tool frame expressed in frame 5 (from the model's ToolFrame).
    const Eigen::Isometry3d &T_link5_tool() const { return m_T_link5_tool; }

private:
    struct Link
    {
        double cosAlpha = 1.0;
        double sinAlpha = 0.0;
        double aMm = 0.0;          //!< [mm]
        double dMm = 0.0;          //!< [mm]
        double thetaOffsetRad = 0.0; //!< [rad]
    };

    std::array<Link, kJointCount> m_links{};
    Eigen::Isometry3d m_T_link5_tool = Eigen::Isometry3d::Identity();
};

} // namespace spoonbot
