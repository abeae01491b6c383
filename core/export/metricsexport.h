#pragma once
// spoonbot.metrics/1: per curve its peaks (null in JSON, empty in CSV when unbounded), the
// values at 0, T/2 and T of the chosen joints, its limit violations and task-space peaks.

#include "compare/comparisoncurve.h"
#include "export/exportschema.h"

#include <QByteArray>
#include <QJsonObject>

#include <vector>

namespace spoonbot {

//! {label, profile, duration_s, note?, error?}: what names a curve in every export.
QJsonObject curveHeadJson(const ComparisonCurve &curve);
//! {joints: [...], violations: [...], phases: [...], phase_durations_s, max_tip_speed_mm_s, ...}
QJsonObject curveMetricsJson(const ComparisonCurve &curve, const JointMask &joints);

//! {"schema": "spoonbot.metrics/1", "units": {...}, "curves": [head + {"metrics": ...}]}
QByteArray metricsToJson(const std::vector<ComparisonCurve> &curves, const JointMask &joints);
//! Header "curve,joint,duration_s,peak_velocity_deg_s,...", one row per planned curve and joint.
QByteArray metricsToCsv(const std::vector<ComparisonCurve> &curves, const JointMask &joints);

} // namespace spoonbot
