#pragma once
// The one call: validate, choose the duration, build the trajectory.

#include "common/error.h"
#include "trajectory/trajectory.h"
#include "trajectory/trajectoryinput.h"

namespace spoonbot {

//! Shortest duration planTrajectory ever returns [s], so that a move of (almost) nothing
//! still has a well-defined, sampleable duration.
inline constexpr double kMinPlanDurationS = 1e-3;

//! Validates `input` (see validateInput) and plans it. With no durationS the duration is
//! the shortest one keeping every joint within the rate limits the profile can honour
//! (boundedRateCount): exact peak scaling for rest-to-rest moves, a bracketing and
//! bisection search (Infeasible if nothing up to kMaxSearchDurationS works) otherwise.
//! A given duration is used as is; its limit violations show in computeMetrics().
Result<Trajectory> planTrajectory(const TrajectoryInput &input);

} // namespace spoonbot
