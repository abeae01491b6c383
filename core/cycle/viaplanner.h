#pragma once
// Multi-segment joint trajectories through waypoints, all joints synchronised per segment.
//
// - Stop: rest-to-rest segments of the chosen profile (the paper's way; the arm stops at
//   every waypoint).
// - Smooth: the minimum-jerk spline (minimumjerkspline.h): v and a continuous at every
//   waypoint, zero at the ends; the profile is not used.
//
// Segment times are given, or allocated from the joint limits: stop mode uses each
// segment's own shortest duration; smooth mode starts from the shortest rest-to-rest quintic
// of each segment, then scales all durations by one factor so the most loaded joint just
// touches its velocity, acceleration or jerk limit (a uniform time scale keeps the path and
// scales v, a, j by 1/k, 1/k^2, 1/k^3). The finished plan is checked against every joint
// limit between the waypoints; an overshoot or a rate beyond a limit is refused with the
// reason (JointLimit), never returned silently.

#include "common/error.h"
#include "cycle/jointplan.h"
#include "robot/robotmodel.h"
#include "trajectory/profilespec.h"

#include <array>
#include <string>
#include <vector>

namespace spoonbot {

enum class ViaMode { Stop, Smooth };

//! "stop" / "smooth"
const char *viaModeName(ViaMode mode);
Result<ViaMode> parseViaMode(const std::string &name);

//! Shortest segment a from-limits allocation gives a waypoint repeated in smooth mode [s].
inline constexpr double kMinViaSegmentS = 0.05;

struct ViaInput
{
    std::vector<JointVector> waypointsDeg; //!< [deg] at least 2, all within the position limits
    ViaMode mode = ViaMode::Smooth;
    ProfileSpec profile;                   //!< stop mode: shape of every segment (must start and end at rest)
    std::vector<double> durationsS;        //!< [s] one per segment (> 0), or empty = from the limits
    std::array<JointLimits, kJointCount> limits{};
    std::string phase;                     //!< phase name of every segment; empty = "segment_1", "segment_2"...
    bool carrying = false;                 //!< marks the segments as carrying food
};

//! True if the profile starts and ends at rest (linear and the paper's parabolic do not).
bool stopsAtRest(const ProfileSpec &profile);

//! Validates, allocates times if needed, plans and checks the limits.
Result<JointPlan> planVia(const ViaInput &input);

} // namespace spoonbot
