#pragma once
// Turns a planned trajectory or plan into a ComparisonCurve: its metrics (an unbounded peak
// is infinite), tip motion and samples. The engineering screen and spoonbot-cli both build
// their curves here, so their exports agree to the last digit.

#include "compare/comparisoncurve.h"
#include "cycle/jointplan.h"
#include "robot/robotmodel.h"
#include "trajectory/trajectory.h"

#include <vector>

namespace spoonbot {

//! Samples per chart over [0, T] [count]: dense enough for jerk steps to show.
inline constexpr int kChartSamples = 401;

//! `count` instants from 0 to `durationS` [s], evenly spaced, both ends exact.
std::vector<double> evenTimes(double durationS, int count);

//! The motion's own state at tS [s], clamped to the plan: at the ends a profile that does
//! not stop (the paper's parabolic) keeps its end velocity instead of the hold's rest.
JointState profileAt(const JointPlan &plan, double tS);

//! One move labelled by its profile, with the profile's own peaks, the free end condition of
//! an even polynomial as its note, and tip motion and series at kChartSamples instants.
ComparisonCurve measureTrajectory(const Trajectory &trajectory, const RobotModel &model);

//! A multi-segment plan: peaks, joins and violations per segment, task-space metrics sampled
//! at `taskRateHz`, series at kChartSamples instants.
ComparisonCurve measurePlan(const QString &label, JointPlan plan, const RobotModel &model, double taskRateHz);

//! The joints that move in any of `curves` (a joint held still is only a flat line).
JointMask movingJoints(const std::vector<ComparisonCurve> &curves);

//! Replaces the curve's series by its samples at `timesS` [s] (each within [0, T]).
void resampleCurve(ComparisonCurve &curve, const std::vector<double> &timesS);

} // namespace spoonbot
