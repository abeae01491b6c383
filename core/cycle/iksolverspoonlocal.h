#pragma once
// Seeded spoon IK for paths sampled finely: a few damped least-squares Newton steps from the
// previous sample (the minimum-norm joint step, so the redundancy follows the seed
// continuously), verified by FK; if it does not converge within the joint limits it falls
// back to the global IkSolverSpoonSearch with the same seed.

#include "common/error.h"
#include "common/types.h"
#include "kinematics/fksolverdh.h"
#include "kinematics/iksolverspoonsearch.h"
#include "kinematics/jacobiansolverdh.h"
#include "kinematics/spoontarget.h"
#include "robot/robotmodel.h"

namespace spoonbot {

//! Task Jacobian: rows tip x, y, z [mm/rad] and pitch [rad/rad]; columns joints.
using SpoonTaskJacobian = Eigen::Matrix<double, 4, kJointCount>;

class IkSolverSpoonLocal
{
public:
    static constexpr int kMaxIterations = 8;
    static constexpr double kToleranceMm = 1e-7;  //!< [mm] tip residual accepted
    static constexpr double kToleranceDeg = 1e-7; //!< [deg] pitch residual accepted
    static constexpr double kDamping = 1e-3;      //!< [mm] damped least-squares lambda

    explicit IkSolverSpoonLocal(const RobotModel &model);

    //! Joint angles [deg] putting the spoon at target, near seedDeg. Errors as the global solver.
    Result<JointVector> cartToJnt(const SpoonTarget &target, const JointVector &seedDeg);
    //! Task Jacobian at qDeg (pitch row = angular velocity about outward x z).
    void jntToTaskJac(const JointVector &qDeg, SpoonTaskJacobian &J) const;

    //! Task Jacobian at the last solution returned.
    const SpoonTaskJacobian &lastTaskJacobian() const { return m_lastJacobian; }
    const FkSolverDh &fk() const { return m_fk; }

private:
    bool withinLimits(const JointVector &qDeg) const;
    void taskJacobian(const LinkFrames &frames, const SpoonPose &pose, SpoonTaskJacobian &J) const;

    FkSolverDh m_fk;
    JacobianSolverDh m_jacobian;
    IkSolverSpoonSearch m_global;
    std::array<JointLimits, kJointCount> m_limits{};
    SpoonTaskJacobian m_lastJacobian = SpoonTaskJacobian::Zero();
};

//! Signed pitch difference a - b wrapped into (-180, 180] [deg].
double pitchDifferenceDeg(double aDeg, double bDeg);

} // namespace spoonbot
