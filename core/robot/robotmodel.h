#pragma once
// The constant description of the arm: DH table, joint and servo limits, spoon tool frame,
// servo calibration. Plain data, no Qt; loading/validation lives in robotconfig.h.

#include "common/types.h"

#include <Eigen/Core>

#include <array>
#include <string>

namespace spoonbot {

//! One row of the standard DH table (paper eq. 9): A_i = Rz(theta) Tz(d) Tx(a) Rx(alpha).
struct DhRow
{
    double aMm = 0.0;           //!< [mm] link length a_i
    double alphaDeg = 0.0;      //!< [deg] link twist alpha_i
    double dMm = 0.0;           //!< [mm] link offset d_i
    double thetaOffsetDeg = 0.0; //!< [deg] added to the joint angle before the DH product
};

//! Position and rate limits of one joint, in joint angle (after calibration).
struct JointLimits
{
    double minDeg = -90.0;        //!< [deg]
    double maxDeg = 90.0;         //!< [deg]
    double maxVelocityDegS = 0.0; //!< [deg/s]   > 0
    double maxAccelDegS2 = 0.0;   //!< [deg/s^2] > 0
    double maxJerkDegS3 = 0.0;    //!< [deg/s^3] > 0
};

//! How a joint angle maps to a servo pulse (used by the firmware and the simulator).
struct ServoCalibration
{
    double zeroPulseUs = 1500.0;   //!< [us] pulse width at joint angle 0
    double usPerDeg = 10.0;        //!< [us/deg] > 0
    int direction = 1;             //!< +1 or -1
    double minPulseUs = 500.0;     //!< [us] hardware floor of the servo
    double maxPulseUs = 2500.0;    //!< [us] hardware ceiling of the servo
};

//! The spoon, expressed in the last DH frame (frame 5).
struct ToolFrame
{
    Eigen::Vector3d tipMm = Eigen::Vector3d::Zero();       //!< [mm] spoon tip in frame 5
    Eigen::Vector3d upNormal = Eigen::Vector3d::UnitY();   //!< unit, spoon bowl "up" in frame 5
    Eigen::Vector3d forward = Eigen::Vector3d::UnitX();    //!< unit, spoon handle direction in frame 5
};

struct RobotModel
{
    std::string name;                              //!< e.g. "Parikh 5-DOF feeding arm"
    std::array<DhRow, kJointCount> dh{};
    std::array<JointLimits, kJointCount> limits{};
    std::array<ServoCalibration, kJointCount> calibration{};
    ToolFrame tool;
    JointVector homeDeg = JointVector::Zero();     //!< [deg] a safe resting configuration
};

} // namespace spoonbot
