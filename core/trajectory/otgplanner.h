#pragma once
// Time-optimal, jerk-limited, synchronised motion from any state within the limits to a
// goal position and velocity (acceleration 0), every joint with its own limits:
//  1. per joint, the set of durations it can meet exactly (DurationSet): its minimum and
//     its blocked intervals, from the farthest and least travel per duration;
//  2. the smallest duration >= every minimum that lies in no joint's blocked interval;
//  3. per joint, the profile of exactly that duration: the extremal profile whose travel
//     equals the distance, or else the blend of the farthest and least profiles that
//     travels exactly the distance (limits are convex, so the blend keeps them).
// No Qt, no heap.

#include "common/error.h"
#include "trajectory/otginput.h"
#include "trajectory/otgtrajectory.h"

namespace spoonbot {

//! The synchronised time-optimal trajectory, or the validation error (validateOtgInput).
Result<OtgTrajectory> planOtg(const OtgInput &input);

} // namespace spoonbot
