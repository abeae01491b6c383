#pragma once
// What a planned segment does per joint: peaks and where they occur, the state at start,
// middle and end, and every limit it breaks, including position overshoot between the ends
// and rates made unbounded by a step in a lower derivative (e.g. linear at its ends).

#include "common/peak.h"
#include "common/quantity.h"
#include "trajectory/trajectory.h"

#include <array>
#include <string>
#include <vector>

namespace spoonbot {

struct JointMetrics
{
    Peak velocity;         //!< [deg/s] largest |v| on [0, T]
    Peak acceleration;     //!< [deg/s^2]
    Peak jerk;             //!< [deg/s^3]
    Peak highestPosition;  //!< [deg] signed maximum of q on [0, T]
    Peak lowestPosition;   //!< [deg] signed minimum of q on [0, T]
    JointSample start;     //!< at t = 0
    JointSample middle;    //!< at t = T / 2
    JointSample end;       //!< at t = T
};

struct LimitViolation
{
    int joint = 0;                              //!< 0-based
    Quantity quantity = Quantity::Velocity;
    double value = 0.0;  //!< offending value (signed q for position, |x| for rates; inf if unbounded)
    double limit = 0.0;  //!< the limit it breaks (min or max for position)
    double tS = 0.0;     //!< [s] where (the earliest step for an unbounded rate)
    bool unbounded = false; //!< infinite: a lower derivative steps at tS

    //! "velocity of joint 5 is 37.005 deg/s at t = 3 s; limit is 30 deg/s"
    std::string toString() const;
};

struct TrajectoryMetrics
{
    std::array<JointMetrics, kJointCount> joints{};
    std::vector<LimitViolation> violations; //!< by joint, then quantity
};

//! Polynomial profiles: peaks exactly at the ends and the roots of the next derivative.
//! Other shapes: dense sampling (1024 intervals) with golden-section refinement. Peaks to
//! ~1e-10 relative either way.
TrajectoryMetrics computeMetrics(const Trajectory &trajectory);
//! One joint (0-based) of computeMetrics; its violations are appended to `violations` if given.
JointMetrics computeJointMetrics(const Trajectory &trajectory, int joint,
                                 std::vector<LimitViolation> *violations = nullptr);

} // namespace spoonbot
