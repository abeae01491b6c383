#pragma once
// Delivery quality of any plan, sampled densely.
//
// Spill angle: the food in the spoon feels the specific force f = a_tip - g, with g =
// (0, 0, -kGravityMS2) (base z up). At rest f = +kGravityMS2 straight up, along a level
// spoon's up-normal: spill angle 0. The spill angle is the angle between the spoon's
// up-normal and f; food stays in the spoon while it is small. Tilt is the angle between
// the up-normal and the vertical.

#include "common/gravity.h"
#include "cycle/jointplan.h"
#include "robot/robotmodel.h"
#include "trajectory/metrics.h"

#include <string>
#include <vector>

namespace spoonbot {

inline constexpr double kDefaultMetricsRateHz = 500.0;  //!< [Hz] sampling of the task-space metrics

struct PhaseMetrics
{
    std::string phase;
    double durationS = 0.0;        //!< [s]
    bool carrying = false;         //!< food in the spoon
    double maxTipSpeedMmS = 0.0;   //!< [mm/s]
    double maxTipAccelMmS2 = 0.0;  //!< [mm/s^2]
    double maxTiltDeg = 0.0;       //!< [deg] up-normal from vertical
    double maxSpillAngleDeg = 0.0; //!< [deg] up-normal from the specific force
};

struct PlanMetrics
{
    double durationS = 0.0;            //!< [s]
    double maxTipSpeedMmS = 0.0;       //!< [mm/s] whole plan
    double maxTipAccelMmS2 = 0.0;      //!< [mm/s^2] whole plan
    double maxTiltDeg = 0.0;           //!< [deg] over the carrying phases
    double maxSpillAngleDeg = 0.0;     //!< [deg] over the carrying phases
    JointVector peakVelocityDegS = JointVector::Zero();  //!< [deg/s]
    JointVector peakAccelDegS2 = JointVector::Zero();    //!< [deg/s^2]
    JointVector peakJerkDegS3 = JointVector::Zero();     //!< [deg/s^3]
    double maxVelocityJumpDegS = 0.0;  //!< [deg/s] largest step of any joint velocity at a segment join
    double maxAccelJumpDegS2 = 0.0;    //!< [deg/s^2] largest step of any joint acceleration at a join
    std::vector<LimitViolation> violations; //!< by segment, joint, quantity; plan time
    std::vector<PhaseMetrics> phases;       //!< in order
};

//! Task-space metrics from FK at rateHz samples (tip acceleration by central differences of
//! 1 ms); joint peaks, joins and violations exactly per segment.
PlanMetrics computePlanMetrics(const JointPlan &plan, const RobotModel &model,
                               double rateHz = kDefaultMetricsRateHz);

} // namespace spoonbot
