#pragma once
// One planned segment: all joints share one duration and one profile. Evaluated
// analytically. Outside [0, T] the trajectory holds: before 0 it reports the start
// position, after T the goal position, both with zero velocity, acceleration and jerk
// (the arm is assumed to hold there). At t = 0 and t = T exactly the profile itself is
// evaluated, so a profile that does not stop (the paper's parabolic, or a non-zero vf)
// reports its true end velocity at T.

#include "common/error.h"
#include "common/types.h"
#include "trajectory/jerkshape.h"
#include "trajectory/otgtrajectory.h"
#include "trajectory/polynomialbasis.h"
#include "trajectory/trajectoryinput.h"

#include <optional>
#include <vector>

namespace spoonbot {

//! One joint at one instant.
struct JointSample
{
    double qDeg = 0.0;   //!< [deg]
    double vDegS = 0.0;  //!< [deg/s]
    double aDegS2 = 0.0; //!< [deg/s^2]
    double jDegS3 = 0.0; //!< [deg/s^3]
};

class Trajectory
{
public:
    //! Built by planTrajectory from a validated input; `shape` is used by LSPB.
    Trajectory(const TrajectoryInput &input, double durationS, const JerkShape &shape);
    //! An S-curve: every joint's own jerk-limited profile (planSCurve).
    Trajectory(const TrajectoryInput &input, const OtgTrajectory &profiles);

    double durationS() const { return m_durationS; } //!< [s]
    const TrajectoryInput &input() const { return m_input; }

    //! All joints at tS [s] (held outside [0, T]).
    JointState at(double tS) const;
    //! One joint (0-based) at tS [s] (held outside [0, T]).
    JointSample jointAt(int joint, double tS) const;

    //! Samples at k / rateHz from 0, plus T itself as the last sample. rateHz must be
    //! finite and > 0, and give at most kMaxSamples samples.
    Result<std::vector<TimedJointState>> sample(double rateHz) const;
    //! Samples at the given times [s], in the given order.
    std::vector<TimedJointState> sampleAt(const std::vector<double> &timesS) const;

    //! Coefficients of q_joint(t) in ascending powers of t [deg/s^k]; InvalidArgument for
    //! non-polynomial profiles or a joint outside 0..4.
    Result<std::vector<double>> coefficients(int joint) const;

    static constexpr std::size_t kMaxSamples = 10'000'000;

private:
    //! s(tau) and tau-derivatives of the shared shape of non-polynomial profiles.
    PolynomialValue<double> shapeAt(double tau) const;

    TrajectoryInput m_input;
    double m_durationS = 0.0;
    JointVector m_deltaDeg = JointVector::Zero(); //!< [deg] goal - start
    CoefficientMatrix m_coefficients;             //!< u^k coefficients, u = 2t/T - 1 (polynomials only) [deg]
    JerkShape m_shape;
    std::optional<OtgTrajectory> m_profiles; //!< per-joint jerk profiles, replacing shape and deltas
};

} // namespace spoonbot
