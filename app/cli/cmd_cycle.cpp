// spoonbot-cli cycle: the whole feeding cycle of one press of Feed, from a poses file
// (spoonbot.samples/1).

#include "commandlist.h"
#include "cycleoptions.h"
#include "options.h"
#include "planout.h"
#include "plotoption.h"
#include "robotoption.h"
#include "violationreport.h"

#include "compare/curvemeasure.h"

namespace spoonbot::cli {

int runCycle(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Plan the feeding cycle home > bowl (dip, scoop, lift) > transit > slow approach > mouth > dwell > "
        "retreat > home and sample it with its phase. With dwell_s 0 the plan holds at the mouth (hold_at_s)."));
    addCycleOptions(parser, QStringLiteral("poses"));
    parser.addOption({QStringLiteral("profile"), QStringLiteral("Profile of the lines and stop-mode legs."), QStringLiteral("name")});
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Sampling rate [Hz]."), QStringLiteral("Hz"), QStringLiteral("50")});
    addPlotOptions(parser);
    addStrictOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    const Result<PosesFile> file = posesFromOptions(parser, QStringLiteral("poses"));
    if (!file)
        return failInput(file.error());
    const auto rate = parseNumber(parser.value(QStringLiteral("rate")), QStringLiteral("rate"), QStringLiteral("Hz"), kRateRange);
    if (!rate)
        return failInput(rate.error());

    FeedingCyclePlanner planner(*model);
    Result<FeedingPlan> planned = planner.plan(file->poses, file->parameters);
    if (!planned)
        return failInput(planned.error());
    // A wait for Done is shown as one plan with the hold point marked.
    JointPlan plan = planned->plan;
    const double holdAtS = plan.durationS();
    if (planned->afterContinue)
        plan.append(*planned->afterContinue);
    QJsonObject context{{QStringLiteral("preset"), QString::fromLatin1(presetName(file->parameters.preset))},
                        {QStringLiteral("mode"), QString::fromLatin1(viaModeName(file->parameters.mode))}};
    if (planned->afterContinue)
        context.insert(QStringLiteral("hold_at_s"), holdAtS);
    ComparisonCurve curve = measurePlan(QStringLiteral("cycle"), plan, *model, kDefaultMetricsRateHz);
    curve.profile = file->parameters.profile;
    return printPlan(parser, curve, *rate, format, context);
}

} // namespace spoonbot::cli
