#pragma once
// Basic value types shared by the whole planning core. No Qt here.

#include "protocol/protocol.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>

namespace spoonbot {

//! Number of joints of the arm (T-R-R-R-R); the wire protocol's, so host and firmware agree.
inline constexpr int kJointCount = proto::kJointCount;

//! One value per joint. Unit depends on use: [deg], [deg/s], [deg/s^2], [deg/s^3], [deg/s^4].
using JointVector = Eigen::Matrix<double, kJointCount, 1>;

//! Position, velocity, acceleration and jerk of all joints at one instant.
struct JointState
{
    JointVector q = JointVector::Zero(); //!< [deg]
    JointVector v = JointVector::Zero(); //!< [deg/s]
    JointVector a = JointVector::Zero(); //!< [deg/s^2]
    JointVector j = JointVector::Zero(); //!< [deg/s^3]
};

//! One sampled instant of a trajectory.
struct TimedJointState
{
    double tS = 0.0; //!< [s] from the start of the trajectory
    JointState state;
};

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
inline constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

} // namespace spoonbot
