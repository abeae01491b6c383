// spoonbot-cli plan: plan one synchronized move and print its samples and metrics
// (spoonbot.samples/1); with --cases, time the planner over a file of cases (plancases.h).

#include "commandlist.h"
#include "jsonout.h"
#include "metricstext.h"
#include "moveoptions.h"
#include "options.h"
#include "plancases.h"
#include "plotoption.h"
#include "robotoption.h"
#include "violationreport.h"

#include "compare/curvemeasure.h"
#include "export/samplesexport.h"

#include <QTextStream>

#include <cmath>

namespace spoonbot::cli {

namespace {

constexpr double kMaxSampleCount = 1e6; //!< [samples] --samples at most

//! The instants of --at, --samples or --rate [s].
Result<std::vector<double>> timesFromOptions(const QCommandLineParser &parser, const Trajectory &trajectory)
{
    if (parser.isSet(QStringLiteral("at")))
        return parseNumberList(parser.value(QStringLiteral("at")), QStringLiteral("at"), QStringLiteral("s"),
                               {0.0, trajectory.durationS()});
    if (parser.isSet(QStringLiteral("samples"))) {
        const auto count = parseNumber(parser.value(QStringLiteral("samples")), QStringLiteral("samples"),
                                       QStringLiteral("samples"), {2.0, kMaxSampleCount});
        if (!count)
            return count.error();
        if (*count != std::floor(*count))
            return Error{ErrorCode::InvalidArgument,
                         QStringLiteral("--samples is %1; must be a whole number").arg(*count).toStdString()};
        return evenTimes(trajectory.durationS(), int(*count));
    }
    const auto rate = parseNumber(parser.value(QStringLiteral("rate")), QStringLiteral("rate"), QStringLiteral("Hz"), kRateRange);
    if (!rate)
        return rate.error();
    const auto samples = trajectory.sample(*rate);
    if (!samples)
        return samples.error();
    std::vector<double> times;
    for (const TimedJointState &sample : *samples)
        times.push_back(sample.tS);
    return times;
}

void printText(const ComparisonCurve &curve)
{
    QTextStream out(stdout);
    out << "profile " << curve.label << ", duration " << QString::number(curve.plan.durationS(), 'f', 4) << " s, "
        << curve.series[0][0].size() << " samples\n";
    if (!curve.note.isEmpty())
        out << "note: " << curve.note << '\n';
    printMetricsText(out, {curve}, kAllJoints);
}

} // namespace

int runPlan(const QStringList &arguments)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Plan one synchronized move of all joints and sample it."));
    parser.addOption({QStringLiteral("profile"), QStringLiteral("Profile: linear, parabolic, cubic, quintic, septic, nonic, poly:N, trapezoidal "
                                                               "(also lspb), cycloidal or scurve (default septic)."),
                      QStringLiteral("name"), QStringLiteral("septic")});
    addMoveOptions(parser);
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Sampling rate [Hz] (default 50)."), QStringLiteral("Hz"), QStringLiteral("50")});
    parser.addOption({QStringLiteral("at"), QStringLiteral("Sample at these times [s], each within 0..T, instead."),
                      QStringLiteral("T1,T2,...")});
    parser.addOption({QStringLiteral("samples"),
                      QStringLiteral("N samples evenly over 0..T instead (the engineering screen's charts have %1).").arg(kChartSamples),
                      QStringLiteral("N")});
    parser.addOption({QStringLiteral("cases"),
                      QStringLiteral("Plan every row of FILE.csv (the Ruckig reference format) with the time-optimal "
                                     "planner instead, printing case,duration_s,plan_ns per row."),
                      QStringLiteral("FILE.csv")});
    addNoLimitsOption(parser);
    addPlotOptions(parser);
    addStrictOption(parser);
    Format format = Format::Text;
    if (const auto exit = parseCommand(parser, arguments, format))
        return *exit;
    if (parser.isSet(QStringLiteral("cases")))
        return runPlanCases(parser.value(QStringLiteral("cases")), format);
    const auto trajectory = planFromOptions(parser, parser.value(QStringLiteral("profile")), jointCheckFromOptions(parser));
    if (!trajectory)
        return failInput(trajectory.error());
    const auto times = timesFromOptions(parser, *trajectory);
    if (!times)
        return failInput(times.error());
    const auto model = robotFromOptions(parser);
    if (!model)
        return failInput(model.error());
    ComparisonCurve curve = measureTrajectory(*trajectory, *model);
    if (const VoidResult plotted = plotFromOptions(parser, {curve}, movingJoints({curve})); !plotted)
        return fail(plotted.error());
    resampleCurve(curve, *times);

    switch (format) {
    case Format::Csv:
        printBytes(samplesToCsv({curve}));
        if (!curve.note.isEmpty())
            QTextStream(stderr) << "spoonbot-cli: note: " << curve.note << Qt::endl; // CSV stays plain rows
        break;
    case Format::Json: printBytes(samplesToJson({curve})); break;
    case Format::Text: printText(curve); break;
    }
    return reportViolations(parser, {curve}, format);
}

} // namespace spoonbot::cli
