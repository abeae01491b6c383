#pragma once
// Tip speed, spoon tilt and spill angle of a single-segment plan at its chart samples.
// One FK per sample: the tip's velocity and acceleration follow exactly from the joint
// rates by the usual chain recursion (angular velocity and acceleration link by link), so
// no neighbouring FK evaluations are needed. At t = 0 and t = T the plan also meets the
// hold outside [0, T]; there the tip is in addition differenced across it (1 ms, as
// cycle/planmetrics does), so a velocity step at an end (the paper's parabolic) shows as
// the spill it causes.

#include "cycle/jointplan.h"
#include "kinematics/fksolverdh.h"
#include "robot/robotmodel.h"

#include <Eigen/Core>

namespace spoonbot {

struct TipMotionPeaks
{
    double maxTipSpeedMmS = 0.0;   //!< [mm/s]
    double maxTiltDeg = 0.0;       //!< [deg] up-normal from vertical
    double maxSpillAngleDeg = 0.0; //!< [deg] up-normal from the specific force
};

class TipMotionScanner
{
public:
    explicit TipMotionScanner(const RobotModel &model);

    //! Folds in the motion's own state (q [deg], v [deg/s], a [deg/s^2]), at an end too.
    void add(const JointState &state);
    //! Folds in an end of `plan` (tS = 0 or its duration) differenced across the hold.
    void addHoldStep(const JointPlan &plan, double tS);
    const TipMotionPeaks &peaks() const { return m_peaks; }

private:
    void fold(const Eigen::Vector3d &upNormal, const Eigen::Vector3d &velocityMmS, const Eigen::Vector3d &accelMmS2);

    FkSolverDh m_fk;
    LinkFrames m_frames{};
    TipMotionPeaks m_peaks;
};

} // namespace spoonbot
