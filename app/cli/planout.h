#pragma once
// Output of multi-segment plans (cycle, via) in spoonbot.samples/1.

#include "options.h"

#include "compare/comparisoncurve.h"

#include <QCommandLineParser>
#include <QJsonObject>

namespace spoonbot::cli {

//! Plots `curve` if --plot asks, samples it at `rateHz` and prints it as `format`; `context`
//! adds top-level JSON keys (a cycle's preset, mode, hold_at_s). Returns the exit code.
int printPlan(const QCommandLineParser &parser, ComparisonCurve curve, double rateHz, Format format,
              const QJsonObject &context);

} // namespace spoonbot::cli
