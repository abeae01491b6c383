#pragma once
// A joint motion that follows a Cartesian path: joint configurations solved by IK at nodes
// equally spaced in the path parameter s [mm], joined per joint by a not-a-knot cubic spline
// q(s) (C2, so joint velocity and acceleration stay continuous), and timed by s(t), a
// single-segment profile of the trajectory module. By the chain rule
//   v = q' s_dot,  a = q'' s_dot^2 + q' s_ddot,  j = q''' s_dot^3 + 3 q'' s_dot s_ddot + q' s_dddot.

#include "common/types.h"
#include "trajectory/trajectory.h"

#include <array>
#include <vector>

namespace spoonbot {

//! What a Cartesian piece can reach, per joint: the exact position range, and upper bounds
//! of the rates (every chain-rule term at its own worst, so never below the true peak).
struct CartesianPieceBounds
{
    JointVector lowestDeg = JointVector::Zero();   //!< [deg] exact
    JointVector highestDeg = JointVector::Zero();  //!< [deg] exact
    JointVector velocityDegS = JointVector::Zero(); //!< [deg/s] >= max |v|
    JointVector accelDegS2 = JointVector::Zero();  //!< [deg/s^2] >= max |a|
    JointVector jerkDegS3 = JointVector::Zero();   //!< [deg/s^3] >= max |j|
};

class CartesianPiece
{
public:
    //! nodesDeg[i] is the configuration at s = i * lengthMm / (nodes - 1) (at least 2 nodes);
    //! `timing` moves its joint 1 from s = 0 to lengthMm [mm] at rest at both ends.
    CartesianPiece(std::vector<JointVector> nodesDeg, double lengthMm, Trajectory timing);

    double durationS() const { return m_timing.durationS(); } //!< [s]
    double lengthMm() const { return m_lengthMm; }           //!< [mm]
    //! Path parameter s [mm] and its time derivatives at local time tS [s].
    JointSample pathAt(double tS) const { return m_timing.jointAt(0, tS); }
    //! All joints at local time tS [s], clamped to [0, T].
    JointState at(double tS) const;
    //! One joint (0-based) at local time tS [s].
    JointSample jointAt(int joint, double tS) const;
    //! The configuration at path parameter sMm [mm] (the spline, between the IK nodes).
    JointVector configurationAt(double sMm) const { return splineAt(sMm).q; }
    //! The profile that times the path.
    const ProfileSpec &timingProfile() const { return m_timing.input().profile; }
    //! From the spline's exact extremes of q and its first three s-derivatives on every
    //! interval and the timing's exact peaks of s_dot, s_ddot, s_dddot: cheap enough to check
    //! every line against the limits before any sampling.
    CartesianPieceBounds bounds() const;
    //! The IK configurations the spline interpolates.
    const std::vector<JointVector> &nodesDeg() const { return m_nodesDeg; }

private:
    struct SplineValue
    {
        JointVector q, d1, d2, d3; //!< q(s) [deg] and its s-derivatives [deg/mm^k]
    };
    SplineValue splineAt(double sMm) const;
    //! Exact peaks of s_dot [mm/s], |s_ddot| [mm/s^2] and |s_dddot| [mm/s^3].
    std::array<double, 3> timingPeaks() const;
    //! The spline on interval i as q0 + b x + m0/2 x^2 + c x^3, x in [0, step] [mm].
    void intervalCoefficients(std::size_t i, JointVector &b, JointVector &c) const;

    std::vector<JointVector> m_nodesDeg;
    std::vector<JointVector> m_secondDerivatives; //!< q''(s) at the nodes [deg/mm^2]
    double m_lengthMm = 0.0;
    double m_stepMm = 0.0; //!< node spacing [mm]
    Trajectory m_timing;
};

} // namespace spoonbot
