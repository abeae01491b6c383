// spoonbot-cli compare: several profiles of one move side by side, like the paper's Table VII
// (velocity and acceleration at 0, T/2 and T, and their peaks), as spoonbot.metrics/1.

#include "commandlist.h"
#include "jsonout.h"
#include "metricstext.h"
#include "moveoptions.h"
#include "options.h"
#include "plotoption.h"
#include "robotoption.h"
#include "violationreport.h"

#include "compare/curvemeasure.h"
#include "export/metricsexport.h"

#include <QTextStream>

namespace spoonbot::cli {

namespace {

//! --joints, or the joints that move in any curve (saying which are left out, on stderr).
Result<JointMask> jointsFromOptions(const QCommandLineParser &parser, const std::vector<ComparisonCurve> &curves)
{
    if (parser.isSet(QStringLiteral("joints")))
        return parseJointNumbers(parser.value(QStringLiteral("joints")), QStringLiteral("joints"));
    const JointMask mask = movingJoints(curves);
    QStringList still;
    for (int j = 0; j < kJointCount; ++j)
        if (!mask[std::size_t(j)])
            still << QString::number(j + 1);
    if (!still.isEmpty())
        QTextStream(stderr) << "spoonbot-cli: note: joints " << still.join(QLatin1Char(','))
                            << " do not move and are not listed (--joints 1,2,3,4,5 lists them)" << Qt::endl;
    return mask;
}

} // namespace

int runCompare(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Velocity and acceleration of several profiles at 0, T/2, T and their peaks."));
    parser.addOption({QStringLiteral("profiles"), QStringLiteral("Comma-separated profile names."), QStringLiteral("names"),
                      QStringLiteral("parabolic,cubic,septic,nonic")});
    parser.addOption({QStringLiteral("joints"),
                      QStringLiteral("Joints to list, e.g. 5 or 1,2,3,4,5 (default: those that move)."),
                      QStringLiteral("J,...")});
    addMoveOptions(parser);
    addNoLimitsOption(parser);
    addPlotOptions(parser);
    addStrictOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    std::vector<ComparisonCurve> curves;
    for (const QString &name : parser.value(QStringLiteral("profiles")).split(QLatin1Char(','))) {
        const auto trajectory = planFromOptions(parser, name.trimmed(), jointCheckFromOptions(parser));
        if (!trajectory)
            return failInput(trajectory.error());
        curves.push_back(measureTrajectory(*trajectory, *model));
    }
    const auto joints = jointsFromOptions(parser, curves);
    if (!joints)
        return failInput(joints.error());
    if (const VoidResult plotted = plotFromOptions(parser, curves, *joints); !plotted)
        return fail(plotted.error());
    switch (format) {
    case Format::Csv: printBytes(metricsToCsv(curves, *joints)); break;
    case Format::Json: printBytes(metricsToJson(curves, *joints)); break;
    case Format::Text: {
        QTextStream out(stdout);
        printMetricsText(out, curves, *joints);
        break;
    }
    }
    return reportViolations(parser, curves, format);
}

} // namespace spoonbot::cli
