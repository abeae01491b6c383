// spoonbot-cli via: a multi-segment move through waypoints, stopping at each or smooth through
// (spoonbot.samples/1).

#include "commandlist.h"
#include "options.h"
#include "planout.h"
#include "plotoption.h"
#include "robotoption.h"
#include "violationreport.h"

#include "compare/curvemeasure.h"

#include "cycle/viaplanner.h"

namespace spoonbot::cli {

int runVia(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Plan a move through joint-space waypoints: stop at each (rest-to-rest segments of the profile) "
        "or smooth through (minimum-jerk quintic spline, v and a continuous)."));
    parser.addOption({QStringLiteral("profile"), QStringLiteral("Segment profile of stop mode."), QStringLiteral("name"),
                      QStringLiteral("quintic")});
    parser.addOption({QStringLiteral("mode"), QStringLiteral("stop|smooth"), QStringLiteral("mode"), QStringLiteral("smooth")});
    parser.addOption({QStringLiteral("waypoints"), QStringLiteral("Waypoints \"q1,..,q5;q1,..,q5;...\" [deg]."),
                      QStringLiteral("list")});
    parser.addOption({QStringLiteral("times"), QStringLiteral("Segment durations T1,T2,... [s]; omitted = from the limits."),
                      QStringLiteral("list")});
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Sampling rate [Hz]."), QStringLiteral("Hz"), QStringLiteral("50")});
    addPlotOptions(parser);
    addStrictOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    ViaInput in;
    in.limits = model->limits;
    const auto profile = parseProfile(parser.value(QStringLiteral("profile")).toStdString());
    if (!profile)
        return failInput(profile.error());
    in.profile = *profile;
    const auto mode = parseViaMode(parser.value(QStringLiteral("mode")).toStdString());
    if (!mode)
        return failInput(mode.error());
    in.mode = *mode;
    if (!parser.isSet(QStringLiteral("waypoints")))
        return failInput(QStringLiteral("--waypoints is required"));
    const QStringList points = parser.value(QStringLiteral("waypoints")).split(QLatin1Char(';'), Qt::SkipEmptyParts);
    for (int i = 0; i < points.size(); ++i) {
        const auto q = parseJointAngles(points[i], QStringLiteral("waypoints[%1]").arg(i + 1), *model, JointCheck::Robot);
        if (!q)
            return failInput(q.error());
        in.waypointsDeg.push_back(*q);
    }
    if (parser.isSet(QStringLiteral("times"))) {
        const auto times = parseNumberList(parser.value(QStringLiteral("times")), QStringLiteral("times"), QStringLiteral("s"),
                                           kDurationRange);
        if (!times)
            return failInput(times.error());
        in.durationsS = *times;
    }
    const auto rate = parseNumber(parser.value(QStringLiteral("rate")), QStringLiteral("rate"), QStringLiteral("Hz"), kRateRange);
    if (!rate)
        return failInput(rate.error());

    const Result<JointPlan> plan = planVia(in);
    if (!plan)
        return failInput(plan.error());
    ComparisonCurve curve = measurePlan(QStringLiteral("via"), *plan, *model, kDefaultMetricsRateHz);
    curve.profile = in.profile;
    return printPlan(parser, curve, *rate, format, {{QStringLiteral("mode"), QString::fromLatin1(viaModeName(in.mode))}});
}

} // namespace spoonbot::cli
