#pragma once
// One quintic segment of all joints, in normalised time tau = t / T on [0, 1]. The piece
// is defined by position, velocity and acceleration at both ends (quintic Hermite), which is
// what the minimum-jerk spline and the via planner need.

#include "common/types.h"
#include "trajectory/trajectory.h"

#include <Eigen/Core>

namespace spoonbot {

class QuinticPiece
{
public:
    //! The quintic with q, v, a given at both ends [deg, deg/s, deg/s^2] over durationS > 0.
    QuinticPiece(const JointState &start, const JointState &end, double durationS);

    double durationS() const { return m_durationS; } //!< [s]
    //! All joints at local time tS [s], clamped to [0, T].
    JointState at(double tS) const;
    //! One joint (0-based) at local time tS [s], clamped to [0, T].
    JointSample jointAt(int joint, double tS) const;
    //! Coefficient of tau^k (k = 0..5) of one joint [deg].
    double coefficient(int k, int joint) const { return m_c(k, joint); }
    //! The same path run in k times the time (v / k, a / k^2, j / k^3), k > 0.
    QuinticPiece stretched(double k) const;

private:
    QuinticPiece() = default;

    double m_durationS = 0.0;
    //! Row k = coefficient of tau^k for every joint [deg].
    Eigen::Matrix<double, 6, kJointCount, Eigen::RowMajor> m_c =
        Eigen::Matrix<double, 6, kJointCount, Eigen::RowMajor>::Zero();
};

} // namespace spoonbot
