#include "plotoption.h"

#include "options.h"

#include <QRegularExpression>

#include <algorithm>
#include <cstring>

#ifdef SPOONBOT_CLI_PLOTS
#include "engineering/chartexport.h"

#include <QApplication>
#endif

namespace spoonbot::cli {

namespace {

const QString kPlot = QStringLiteral("plot");
constexpr NumberRange kPlotPixels{16.0, 16384.0}; //!< [px] per side
constexpr NumberRange kPlotScale{0.25, 8.0};      //!< device pixel ratio

Result<QSize> parseSize(const QString &text)
{
    const QRegularExpressionMatch match = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(text.trimmed());
    if (!match.hasMatch())
        return Error{ErrorCode::InvalidArgument,
                     QStringLiteral("--plot-size is '%1'; must be WIDTHxHEIGHT in px, e.g. 1600x1000").arg(text).toStdString()};
    const auto width = parseNumber(match.captured(1), QStringLiteral("plot-size width"), QStringLiteral("px"), kPlotPixels);
    if (!width)
        return width.error();
    const auto height = parseNumber(match.captured(2), QStringLiteral("plot-size height"), QStringLiteral("px"), kPlotPixels);
    if (!height)
        return height.error();
    return QSize(int(*width), int(*height));
}

} // namespace

void addPlotOptions(QCommandLineParser &parser)
{
    parser.addOption({kPlot, QStringLiteral("Also draw the q, v, a and jerk charts into FILE (.png or .svg)."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("plot-size"), QStringLiteral("Size of the PNG [px] (default 1600x1000)."),
                      QStringLiteral("WxH"), QStringLiteral("1600x1000")});
    parser.addOption({QStringLiteral("plot-scale"),
                      QStringLiteral("Pixels per point of text and lines (default 2, as on a HiDPI screen)."),
                      QStringLiteral("S"), QStringLiteral("2")});
}

VoidResult plotFromOptions(const QCommandLineParser &parser, const std::vector<ComparisonCurve> &curves,
                       const JointMask &shown)
{
    if (!parser.isSet(kPlot))
        return Done{};
    const auto pixels = parseSize(parser.value(QStringLiteral("plot-size")));
    if (!pixels)
        return pixels.error();
    const auto scale = parseNumber(parser.value(QStringLiteral("plot-scale")), QStringLiteral("plot-scale"),
                                   QStringLiteral("px/pt"), kPlotScale);
    if (!scale)
        return scale.error();
#ifdef SPOONBOT_CLI_PLOTS
    QStringList labels;
    for (const ComparisonCurve &curve : curves)
        labels << curve.label;
    return plotCurves(curves, shown, parser.value(kPlot), PlotSize{*pixels, *scale},
                      QStringLiteral("spoonbot: %1").arg(labels.join(QStringLiteral(", "))));
#else
    Q_UNUSED(curves);
    Q_UNUSED(shown);
    return Error{ErrorCode::InvalidArgument, "--plot needs the charts: this spoonbot-cli was built without the GUI"};
#endif
}

std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv)
{
#ifdef SPOONBOT_CLI_PLOTS
    const bool plot = std::any_of(argv + 1, argv + argc, [](const char *argument) {
        return std::strcmp(argument, "--plot") == 0 || std::strncmp(argument, "--plot=", 7) == 0;
    });
    if (plot) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        return std::make_unique<QApplication>(argc, argv);
    }
#endif
    return std::make_unique<QCoreApplication>(argc, argv);
}

} // namespace spoonbot::cli
