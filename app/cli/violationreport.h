#pragma once
// Violations are never silent: every format reports them (the text output in its body, CSV
// and JSON also on stderr, where a redirected stdout cannot hide them), and --strict turns
// any violation into exit code 3.

#include "options.h"

#include "compare/comparisoncurve.h"

#include <QCommandLineParser>

#include <vector>

namespace spoonbot::cli {

void addStrictOption(QCommandLineParser &parser);
//! Prints every violation of `curves` to stderr unless the text output lists them; returns
//! kExitViolation under --strict when there is one, else kExitOk.
int reportViolations(const QCommandLineParser &parser, const std::vector<ComparisonCurve> &curves, Format format);

} // namespace spoonbot::cli
