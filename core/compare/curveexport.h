#pragma once
// Writes the compared curves' samples (the ones charted) for other tools: CSV in wide form
// (one row per curve and instant) and JSON with the metrics. Atomic (writeFileAtomically).

#include "common/error.h"
#include "compare/comparisoncurve.h"

#include <QByteArray>
#include <QString>

#include <vector>

namespace spoonbot {

//! Header "curve,t_s,q1_deg..q5_deg,v1_deg_s..,a1_deg_s2..,j1_deg_s3..", then every sample.
QByteArray curvesToCsv(const std::vector<ComparisonCurve> &curves);
//! {"schema": "spoonbot.compare/1", "curves": [{label, duration_s, error?, metrics, samples}]}.
QByteArray curvesToJson(const std::vector<ComparisonCurve> &curves);

//! curvesToCsv() / curvesToJson() written atomically; DiskFull or Io, old file kept, on failure.
Status saveCurvesCsv(const std::vector<ComparisonCurve> &curves, const QString &path);
Status saveCurvesJson(const std::vector<ComparisonCurve> &curves, const QString &path);

} // namespace spoonbot
