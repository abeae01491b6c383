#pragma once
// A joint motion that follows a Cartesian path: joint configurations solved by IK at nodes
// equally spaced in the path parameter s [mm], joined per joint by a natural cubic spline
// q(s) (C2, so joint velocity and acceleration stay continuous), and timed by s(t), a
// single-segment profile of the trajectory module. By the chain rule
//   v = q' s_dot,  a = q'' s_dot^2 + q' s_ddot,  j = q''' s_dot^3 + 3 q'' s_dot s_ddot + q' s_dddot.

#include "common/types.h"
#include "trajectory/trajectory.h"

#include <vector>

namespace spoonbot {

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
    //! The IK configurations the spline interpolates.
    const std::vector<JointVector> &nodesDeg() const { return m_nodesDeg; }

private:
    struct SplineValue
    {
        JointVector q, d1, d2, d3; //!< q(s) [deg] and its s-derivatives [deg/mm^k]
    };
    SplineValue splineAt(double sMm) const;

    std::vector<JointVector> m_nodesDeg;
    std::vector<JointVector> m_secondDerivatives; //!< q''(s) at the nodes [deg/mm^2]
    double m_lengthMm = 0.0;
    double m_stepMm = 0.0; //!< node spacing [mm]
    Trajectory m_timing;
};

} // namespace spoonbot
