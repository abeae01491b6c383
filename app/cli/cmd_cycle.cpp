// spoonbot-cli cycle: the whole feeding cycle of one press of Feed, from a poses file.

#include "commandlist.h"
#include "jsonout.h"
#include "options.h"
#include "planoutput.h"
#include "robotoption.h"

#include "cycle/feedingcycle.h"
#include "cycle/posesfile.h"

namespace spoonbot::cli {

namespace {

//! Options override the poses file's parameters.
Status applyOptions(const QCommandLineParser &parser, CycleParameters &p)
{
    const auto text = [&](const char *name) { return parser.value(QLatin1String(name)).toStdString(); };
    if (parser.isSet(QStringLiteral("profile"))) {
        const auto profile = parseProfile(text("profile"));
        if (!profile)
            return profile.error();
        p.profile = *profile;
    }
    if (parser.isSet(QStringLiteral("preset"))) {
        const auto preset = parseSpeedPreset(text("preset"));
        if (!preset)
            return preset.error();
        p.preset = *preset;
    }
    if (parser.isSet(QStringLiteral("mode"))) {
        const auto mode = parseViaMode(text("mode"));
        if (!mode)
            return mode.error();
        p.mode = *mode;
    }
    if (parser.isSet(QStringLiteral("bowl"))) {
        bool ok = false;
        p.bowl = parser.value(QStringLiteral("bowl")).toInt(&ok);
        if (!ok)
            return Error{ErrorCode::InvalidArgument, "--bowl is '" + text("bowl") + "'; must be a 0-based index"};
    }
    return Done{};
}

} // namespace

int runCycle(const QStringList &arguments)
{
    const QStringList formats = {QStringLiteral("json"), QStringLiteral("csv")};
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Plan the feeding cycle home > bowl (dip, scoop, lift) > transit > slow approach > mouth > dwell > "
        "retreat > home and sample it with its phase. With dwell_s 0 the plan holds at the mouth (hold_at_s)."));
    parser.addOption({QStringLiteral("poses"), QStringLiteral("Poses file (JSON, schema_version 1)."), QStringLiteral("file")});
    parser.addOption({QStringLiteral("bowl"), QStringLiteral("Bowl index, 0-based."), QStringLiteral("N")});
    parser.addOption({QStringLiteral("profile"), QStringLiteral("Profile of the lines and stop-mode legs."), QStringLiteral("name")});
    parser.addOption({QStringLiteral("preset"), QStringLiteral("gentle|normal|fast"), QStringLiteral("name")});
    parser.addOption({QStringLiteral("mode"), QStringLiteral("stop|smooth joint legs"), QStringLiteral("mode")});
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Sampling rate [Hz]."), QStringLiteral("Hz"), QStringLiteral("50")});
    addRobotOption(parser);
    addFormatOption(parser, formats);
    if (const auto exit = parseArguments(parser, arguments))
        return *exit;

    const auto format = formatOption(parser, formats);
    if (!format)
        return failInput(format.error());
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    if (!parser.isSet(QStringLiteral("poses")))
        return failInput(QStringLiteral("--poses is required"));
    Result<PosesFile> file = loadPosesFile(parser.value(QStringLiteral("poses")));
    if (!file)
        return failInput(file.error());
    if (Status s = applyOptions(parser, file.value().parameters); !s)
        return failInput(s.error());
    const auto rate = parseNumber(parser.value(QStringLiteral("rate")), QStringLiteral("rate"), QStringLiteral("Hz"));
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
    const auto samples = plan.sample(*rate);
    if (!samples)
        return failInput(samples.error());
    if (*format == Format::Csv) {
        printPlanCsv(plan, *samples);
        return kExitOk;
    }
    QJsonObject out = planToJson(plan, *samples);
    if (planned->afterContinue)
        out.insert(QStringLiteral("hold_at_s"), holdAtS);
    out.insert(QStringLiteral("preset"), QString::fromLatin1(toString(file->parameters.preset)));
    out.insert(QStringLiteral("mode"), QString::fromLatin1(toString(file->parameters.mode)));
    out.insert(QStringLiteral("profile"), QString::fromStdString(toString(file->parameters.profile)));
    out.insert(QStringLiteral("metrics"), metricsToJson(computePlanMetrics(plan, *model)));
    printJson(out);
    return kExitOk;
}

} // namespace spoonbot::cli
