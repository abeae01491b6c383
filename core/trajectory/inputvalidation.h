#pragma once
// The one place a TrajectoryInput is checked, before any math.

#include "common/error.h"
#include "trajectory/trajectoryinput.h"

namespace spoonbot {

//! Ok, or the first problem found, in this order: non-finite numbers (InvalidArgument),
//! non-positive duration (InvalidArgument), bad limits (InvalidArgument), polynomial order
//! out of 1..kMaxPolynomialOrder (InvalidArgument), start/goal outside the position limits
//! and boundary rates above the rate limits (JointLimit), boundary conditions the profile
//! cannot meet (Infeasible). Messages name the joint (1-based), quantity, value and unit.
VoidResult validateInput(const TrajectoryInput &input);

} // namespace spoonbot
