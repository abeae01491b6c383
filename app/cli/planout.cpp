#include "planout.h"

#include "jsonout.h"
#include "plotoption.h"
#include "violationreport.h"

#include "metricstext.h"

#include "compare/curvemeasure.h"
#include "export/samplesexport.h"

#include <QTextStream>

namespace spoonbot::cli {

namespace {

void printText(const ComparisonCurve &curve, const QJsonObject &context)
{
    QTextStream out(stdout);
    out << curve.label << ", duration " << QString::number(curve.plan.durationS(), 'f', 3) << " s, "
        << curve.series[0][0].size() << " samples";
    if (curve.profile)
        out << ", profile " << QString::fromStdString(toString(*curve.profile));
    for (auto it = context.begin(); it != context.end(); ++it)
        out << ", " << it.key() << ' ' << it.value().toVariant().toString();
    out << "\nphase              start [s]  duration [s]\n";
    for (const PhaseSpan &span : curve.plan.phases()) {
        out << QString::fromStdString(span.phase).leftJustified(16) << QString::number(span.startS, 'f', 3).rightJustified(12)
            << QString::number(span.durationS, 'f', 3).rightJustified(14) << '\n';
    }
    const CurveMetrics &m = curve.metrics;
    out << "max spill angle " << QString::number(m.maxSpillAngleDeg, 'f', 2) << " deg, max tilt "
        << QString::number(m.maxTiltDeg, 'f', 2) << " deg, max tip speed " << QString::number(m.maxTipSpeedMmS, 'f', 1)
        << " mm/s, max tip acceleration " << QString::number(m.maxTipAccelMmS2, 'f', 1) << " mm/s^2\n";
    out << "largest step at a join: velocity " << QString::number(m.maxVelocityJumpDegS, 'f', 3) << " deg/s, acceleration "
        << QString::number(m.maxAccelJumpDegS2, 'f', 3) << " deg/s^2\n";
    printMetricsText(out, {curve}, kAllJoints);
}

} // namespace

int printPlan(const QCommandLineParser &parser, ComparisonCurve curve, double rateHz, Format format,
              const QJsonObject &context)
{
    if (const VoidResult plotted = plotFromOptions(parser, {curve}, kAllJoints); !plotted)
        return fail(plotted.error());
    const auto samples = curve.plan.sample(rateHz);
    if (!samples)
        return failInput(samples.error());
    std::vector<double> times;
    for (const TimedJointState &sample : *samples)
        times.push_back(sample.tS);
    resampleCurve(curve, times);
    switch (format) {
    case Format::Csv: printBytes(samplesToCsv({curve})); break;
    case Format::Json: printBytes(samplesToJson({curve}, context)); break;
    case Format::Text: printText(curve, context); break;
    }
    return reportViolations(parser, {curve}, format);
}

} // namespace spoonbot::cli
