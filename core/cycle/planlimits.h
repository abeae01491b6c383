#pragma once
// Checks a whole plan against the joint limits, between the waypoints too: position
// (overshoot) always, and every rate the segment's motion keeps bounded (a profile whose
// acceleration steps has no finite jerk to check; see boundedRateCount).

#include "common/error.h"
#include "cycle/jointplan.h"
#include "cycle/motionpeaks.h"
#include "robot/robotmodel.h"
#include "trajectory/metrics.h"

#include <array>
#include <vector>

namespace spoonbot {

//! Every limit broken, segment by segment; tS is plan time [s].
std::vector<LimitViolation> findLimitViolations(const JointPlan &plan,
                                                const std::array<JointLimits, kJointCount> &limits);
//! The same from peaks already known, one per segment in order (exact ones: a planner that
//! needed them anyway need not scan again).
std::vector<LimitViolation> findLimitViolations(const JointPlan &plan,
                                                const std::array<JointLimits, kJointCount> &limits,
                                                const std::vector<MotionPeaks> &peaks);

//! JointLimit naming the phase, the joint, the quantity, the value, the time and the limit,
//! followed by `hint` (what to change) if it is not empty.
Error limitError(const JointPlan &plan, const LimitViolation &violation, const std::string &hint = {});

//! Rates (1 = v, 2 = + a, 3 = + j) the motion keeps finite.
int boundedRates(const SegmentMotion &motion);

} // namespace spoonbot
