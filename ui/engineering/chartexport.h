#pragma once
// Pictures of the engineering screen's charts for reports and the README, drawn by the
// screen's own CurveCharts without its hover read-out: PNG at a chosen size and scale, or
// SVG (vectors). spoonbot-cli --plot and the screen's Export PNG…/SVG… both call this.

#include "common/error.h"
#include "compare/comparisoncurve.h"

#include <QSize>
#include <QString>

#include <vector>

namespace spoonbot {

struct PlotSize
{
    QSize pixels{1600, 1000}; //!< [px] of the PNG; the SVG's size is pixels / scale
    double scale = 2.0;       //!< device pixel ratio: 2 draws text and lines twice as large as 1
};

//! Renders `curves` (the joints flagged in `shown`) into `path`, PNG or SVG by its suffix.
//! InvalidArgument for another suffix or a size below 1 px, Io naming the path if it cannot
//! be written.
VoidResult plotCurves(const std::vector<ComparisonCurve> &curves, const JointMask &shown, const QString &path,
                  const PlotSize &size, const QString &title);

} // namespace spoonbot
