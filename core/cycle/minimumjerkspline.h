#pragma once
// The minimum-jerk interpolating spline through joint-space waypoints: the curve through
// every waypoint at the given times that minimises the integral of squared jerk, with
// v = a = 0 at both ends. It is piecewise quintic and C4 (jerk and snap continuous) at the
// interior waypoints, so its via velocities and accelerations follow from one linear system:
// jerk and snap continuity at each interior waypoint, 2 (n - 1) unknowns for n segments,
// one LU factorisation shared by the five joints.

#include "common/error.h"
#include "common/types.h"
#include "cycle/quinticpiece.h"

#include <vector>

namespace spoonbot {

//! n + 1 waypoints [deg] and n segment durations [s] (each > 0) → n quintic pieces.
//! InvalidArgument if the counts disagree or fewer than 2 waypoints are given.
Result<std::vector<QuinticPiece>> minimumJerkSpline(const std::vector<JointVector> &waypointsDeg,
                                                   const std::vector<double> &durationsS);

} // namespace spoonbot
