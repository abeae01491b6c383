#pragma once
// The text form of spoonbot.metrics/1: one row per curve and joint, "unbounded" for a peak
// that has no finite value, then every violation.

#include "compare/comparisoncurve.h"
#include "export/exportschema.h"

#include <QTextStream>

#include <vector>

namespace spoonbot::cli {

void printMetricsText(QTextStream &out, const std::vector<ComparisonCurve> &curves, const JointMask &joints);

} // namespace spoonbot::cli
