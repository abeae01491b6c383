#pragma once
// --plot FILE.png|svg, --plot-size WxH, --plot-scale S: the q/v/a/j charts of what a command
// planned, drawn offscreen by the engineering screen's own chart code.

#include "common/error.h"
#include "compare/comparisoncurve.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <memory>
#include <vector>

namespace spoonbot::cli {

void addPlotOptions(QCommandLineParser &parser);
//! Draws `curves` (the joints in `shown`) when --plot is set; Done when it is not.
VoidResult plotFromOptions(const QCommandLineParser &parser, const std::vector<ComparisonCurve> &curves,
                       const JointMask &shown);

//! A QApplication on the offscreen platform when the arguments ask for --plot (charts need
//! widgets, a display they do not), else a QCoreApplication.
std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv);

} // namespace spoonbot::cli
