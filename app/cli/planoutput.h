#pragma once
// Output of multi-segment plans (cycle, via): samples with their phase, and the metrics.

#include "cycle/jointplan.h"
#include "cycle/planmetrics.h"

#include <QJsonObject>

#include <vector>

namespace spoonbot::cli {

//! metrics: max_spill_angle_deg, max_tilt_deg, max_velocity_jump [deg/s],
//! max_acceleration_jump [deg/s^2], phase_durations_s {phase: s}, tip and joint peaks, violations.
QJsonObject metricsToJson(const PlanMetrics &metrics);
//! { duration_s, phases: [{phase, start_s, duration_s}], samples: [{t, phase, q, v, a, j}] }
QJsonObject planToJson(const JointPlan &plan, const std::vector<TimedJointState> &samples);
//! t,phase,q1..q5,v1..v5,a1..a5,j1..j5 rows to stdout.
void printPlanCsv(const JointPlan &plan, const std::vector<TimedJointState> &samples);

} // namespace spoonbot::cli
