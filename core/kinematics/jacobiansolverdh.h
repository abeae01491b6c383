#pragma once
// Geometric Jacobian of the spoon tip, from the DH frames.

#include "common/types.h"
#include "kinematics/fksolverdh.h"
#include "robot/robotmodel.h"

#include <Eigen/Core>

namespace spoonbot {

//! Rows 0-2: tip linear velocity [mm/rad]; rows 3-5: angular velocity [rad/rad];
//! column i: joint i, per radian of joint motion. Base frame.
using SpoonJacobian = Eigen::Matrix<double, 6, kJointCount>;

class JacobianSolverDh
{
public:
    explicit JacobianSolverDh(const RobotModel &model) : m_fk(model) {}

    //! J_base_tip at joint angles qDeg [deg].
    void jntToJac(const JointVector &qDeg, SpoonJacobian &J_base_tip) const;
    //! The same from frames already computed by FkSolverDh::jntToFrames() (solvers that need
    //! the pose and the Jacobian at one configuration compute the frames once).
    void framesToJac(const LinkFrames &T_base_link, SpoonJacobian &J_base_tip) const;

private:
    FkSolverDh m_fk;
};

} // namespace spoonbot
