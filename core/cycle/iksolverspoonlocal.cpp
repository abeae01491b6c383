#include "cycle/iksolverspoonlocal.h"

#include <Eigen/Cholesky>

#include <cmath>

namespace spoonbot {

double pitchDifferenceDeg(double aDeg, double bDeg)
{
    double d = std::fmod(aDeg - bDeg, 360.0);
    if (d > 180.0)
        d -= 360.0;
    else if (d <= -180.0)
        d += 360.0;
    return d;
}

IkSolverSpoonLocal::IkSolverSpoonLocal(const RobotModel &model)
    : m_fk(model)
    , m_jacobian(model)
    , m_global(model)
    , m_limits(model.limits)
{
}

void IkSolverSpoonLocal::jntToTaskJac(const JointVector &qDeg, SpoonTaskJacobian &J) const
{
    LinkFrames frames;
    m_fk.jntToFrames(qDeg, frames);
    taskJacobian(frames, m_fk.spoonFromFrames(frames), J);
}

void IkSolverSpoonLocal::taskJacobian(const LinkFrames &frames, const SpoonPose &pose, SpoonTaskJacobian &J) const
{
    SpoonJacobian full;
    m_jacobian.framesToJac(frames, full);
    Eigen::Vector3d outward(pose.tipMm.x(), pose.tipMm.y(), 0.0);
    if (outward.norm() < 1e-9)
        outward = Eigen::Vector3d(frames[1].linear()(0, 0), frames[1].linear()(1, 0), 0.0);
    // Turning the handle about outward x z raises it: pitch rate = omega . (outward x z).
    const Eigen::Vector3d pitchAxis = outward.normalized().cross(Eigen::Vector3d::UnitZ());
    J.topRows<3>() = full.topRows<3>();
    J.row(3) = pitchAxis.transpose() * full.bottomRows<3>();
}

bool IkSolverSpoonLocal::withinLimits(const JointVector &qDeg) const
{
    for (int j = 0; j < kJointCount; ++j) {
        const JointLimits &l = m_limits[static_cast<std::size_t>(j)];
        if (!(qDeg[j] >= l.minDeg && qDeg[j] <= l.maxDeg))
            return false;
    }
    return true;
}

Result<JointVector> IkSolverSpoonLocal::cartToJnt(const SpoonTarget &target, const JointVector &seedDeg)
{
    JointVector q = seedDeg;
    for (int iteration = 0; iteration <= kMaxIterations; ++iteration) {
        // One FK per step gives both the residual and the Jacobian.
        LinkFrames frames;
        m_fk.jntToFrames(q, frames);
        const SpoonPose pose = m_fk.spoonFromFrames(frames);
        Eigen::Vector4d error;
        error.head<3>() = target.tipMm - pose.tipMm;
        error[3] = degToRad(pitchDifferenceDeg(target.pitchDeg, pose.pitchDeg));
        const bool converged = error.head<3>().norm() < kToleranceMm && std::abs(radToDeg(error[3])) < kToleranceDeg;
        if ((converged && !withinLimits(q)) || (!converged && iteration == kMaxIterations))
            break;
        taskJacobian(frames, pose, m_lastJacobian);
        if (converged)
            return q;
        const SpoonTaskJacobian &J = m_lastJacobian;
        const Eigen::Matrix4d JJt = J * J.transpose() + kDamping * kDamping * Eigen::Matrix4d::Identity();
        const Eigen::Matrix<double, kJointCount, 1> stepRad = J.transpose() * JJt.llt().solve(error);
        q += stepRad * (180.0 / kPi);
    }
    Result<JointVector> global = m_global.cartToJnt(target, seedDeg);
    if (global)
        jntToTaskJac(*global, m_lastJacobian);
    return global;
}

} // namespace spoonbot
